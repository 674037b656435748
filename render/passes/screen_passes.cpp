#include "render/passes/screen_passes.h"

#include "render/passes/compute_dispatch.h"
#include "shaders/screen_interface.h"

namespace cliphud {
namespace {

TextureDesc singleSample(TextureDesc d, GLenum format) {
    d.samples = 1;
    d.format = format;
    return d;
}

} // namespace

ResolvedTargets MsaaResolvePass::add(FrameGraph& graph, ResourceId colour, ResourceId depth,
                                     ResourceId normalRoughness, ResourceId specularChroma,
                                     int samples, MsaaDepth depthMode, const std::string& reason) {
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
            b.read(specularChroma);
            out.specularChroma =
                b.create("resolved specular chroma", singleSample(cd, GL_RGB10_A2));
        }
        ResolvedTargets o = out;
        const gl::Program* program = normalRoughness >= 0 ? &mWithNormals : &mColourDepth;
        return [=](PassContext& ctx) {
            program->use();
            program->set("uSamples", samples);
            program->set("uDepthMode", int(depthMode));
            glBindTextureUnit(MSAA_IN_COLOUR, ctx.texture(colour));
            glBindTextureUnit(MSAA_IN_DEPTH, ctx.texture(depth));
            glBindImageTexture(MSAA_OUT_COLOUR, ctx.texture(o.colour), 0, GL_FALSE, 0,
                               GL_WRITE_ONLY, GL_RGBA16F);
            glBindImageTexture(MSAA_OUT_DEPTH, ctx.texture(o.depth), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                               GL_R32F);
            if (o.normalRoughness >= 0) {
                glBindTextureUnit(MSAA_IN_NORMAL, ctx.texture(normalRoughness));
                glBindImageTexture(MSAA_OUT_NORMAL, ctx.texture(o.normalRoughness), 0, GL_FALSE, 0,
                                   GL_WRITE_ONLY, GL_RGBA16F);
                glBindTextureUnit(MSAA_IN_CHROMA, ctx.texture(specularChroma));
                glBindImageTexture(MSAA_OUT_CHROMA, ctx.texture(o.specularChroma), 0, GL_FALSE, 0,
                                   GL_WRITE_ONLY, GL_RGB10_A2);
            }
            const TextureDesc& d = ctx.desc(o.colour);
            dispatchOver(d.width, d.height);
            unbindUnits(MSAA_IN_UNITS);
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
            glBindTextureUnit(TONEMAP_IN_HDR, ctx.texture(hdr));
            glBindImageTexture(TONEMAP_OUT_DISPLAY, ctx.texture(o), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                               GL_RGBA8);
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
