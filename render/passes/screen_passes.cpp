#include "render/passes/screen_passes.h"

#include "render/passes/compute_dispatch.h"

namespace cliphud {
namespace {

TextureDesc singleSample(TextureDesc d, GLenum format) {
    d.samples = 1;
    d.format = format;
    return d;
}

} // namespace

ResolvedTargets MsaaResolvePass::add(FrameGraph& graph, ResourceId colour, ResourceId depth,
                                     ResourceId normalRoughness, int samples, MsaaDepth depthMode,
                                     const std::string& reason) {
    ResolvedTargets out;
    graph.addPass("msaa-resolve", reason, [&](PassBuilder& b) {
        b.read(colour);
        b.read(depth);
        const TextureDesc cd = b.desc(colour);
        out.colour = b.create("resolved colour", singleSample(cd, GL_RGBA16F));
        out.depth = b.create("resolved depth", singleSample(cd, GL_R32F));
        if (normalRoughness >= 0) {
            b.read(normalRoughness);
            out.normalRoughness =
                b.create("resolved normal+roughness", singleSample(cd, GL_RGBA16F));
        }
        ResolvedTargets o = out;
        const gl::Program* program = normalRoughness >= 0 ? &mWithNormals : &mColourDepth;
        return [=](PassContext& ctx) {
            program->use();
            program->set("uSamples", samples);
            program->set("uDepthMode", int(depthMode));
            glBindTextureUnit(0, ctx.texture(colour));
            glBindTextureUnit(1, ctx.texture(depth));
            glBindImageTexture(0, ctx.texture(o.colour), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glBindImageTexture(1, ctx.texture(o.depth), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
            if (o.normalRoughness >= 0) {
                glBindTextureUnit(2, ctx.texture(normalRoughness));
                glBindImageTexture(2, ctx.texture(o.normalRoughness), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                                   GL_RGBA16F);
            }
            const TextureDesc& d = ctx.desc(o.colour);
            dispatchOver(d.width, d.height);
            unbindUnits(3);
        };
    });
    return out;
}

ResourceId TonemapPass::add(FrameGraph& graph, ResourceId hdr, float exposure,
                            const std::string& reason) {
    ResourceId out = -1;
    graph.addPass("tonemap", reason, [&](PassBuilder& b) {
        b.read(hdr);
        out = b.create("display image", singleSample(b.desc(hdr), GL_RGBA8));
        ResourceId o = out;
        const gl::Program* program = &mProgram;
        return [=](PassContext& ctx) {
            program->use();
            program->set("uExposure", exposure);
            glBindTextureUnit(0, ctx.texture(hdr));
            glBindImageTexture(0, ctx.texture(o), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
            const TextureDesc& d = ctx.desc(o);
            dispatchOver(d.width, d.height);
            unbindUnits(1);
        };
    });
    return out;
}

void PresentPass::add(FrameGraph& graph, ResourceId image, ResourceId output,
                      const std::string& reason) {
    graph.addPass("present", reason, [&](PassBuilder& b) {
        b.read(image);
        b.write(output);
        b.markOutput();
        return [=](PassContext& ctx) {
            const TextureDesc& d = ctx.desc(image);
            GLuint src = ctx.framebuffer({image}, -1);
            GLuint dst = ctx.framebuffer({output}, -1);
            glBlitNamedFramebuffer(src, dst, 0, 0, d.width, d.height, 0, 0, d.width, d.height,
                                   GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glBindFramebuffer(GL_FRAMEBUFFER, dst);
        };
    });
}

} // namespace cliphud
