#include "render/passes/ssr_pass.h"

#include "render/passes/compute_dispatch.h"
#include "render/passes/forward_pass.h"
#include "shaders/environment_interface.h"
#include "shaders/screen_interface.h"

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

// The rays' parameters and the buffers they march, fixed when a pass is added: the history
// copies are this frame's to read until ssr-history overwrites them at the end of the frame.
struct Rays {
    glm::mat4 proj{1.0f};
    bool orthographic = false;
    glm::mat4 reproject{1.0f}; // this frame's view space -> the marched buffers' clip space
    SsrOptions options;
    int frameIndex = 0;
    int levels = 1;
    GLuint historyColour = 0; // 0: march this frame's colour and depth
    GLuint historyDepth = 0;
    ResourceId colour = -1;
    ResourceId depth = -1;
    ResourceId normalRoughness = -1;
};

void bind(const gl::Program& program, const Rays& r, PassContext& ctx) {
    program.use();
    program.set("uProj", r.proj);
    program.set("uInvProj", glm::inverse(r.proj));
    program.set("uOrthographic", r.orthographic ? 1 : 0);
    program.set("uReproject", r.reproject);
    program.set("uInvReproject", glm::inverse(r.reproject));
    program.set("uMaxSteps", r.options.maxSteps);
    program.set("uStepSize", r.options.stepSize);
    program.set("uStride", r.options.stride);
    program.set("uThickness", r.options.thickness);
    program.set("uMaxDistance", r.options.maxDistance);
    program.set("uEdgeFade", r.options.edgeFade);
    program.set("uFacingFade", r.options.facingFade);
    program.set("uRoughnessCutoff", r.options.roughnessCutoff);
    program.set("uJitter", r.options.jitter);
    program.set("uFrame", r.frameIndex);
    program.set("uHiZLevels", r.levels);
    glBindTextureUnit(SSR_TRACE_COLOUR, r.historyColour ? r.historyColour : ctx.texture(r.colour));
    glBindTextureUnit(SSR_TRACE_DEPTH, r.historyDepth ? r.historyDepth : ctx.texture(r.depth));
    glBindTextureUnit(SSR_TRACE_NORMAL_ROUGHNESS, ctx.texture(r.normalRoughness));
    glBindTextureUnit(SSR_TRACE_ORIGIN_DEPTH, ctx.texture(r.depth));
}

Rays raysOf(const SsrFrame& f, bool history, GLuint historyColour, GLuint historyDepth,
            const glm::mat4& historyViewProj) {
    Rays rays;
    rays.proj = f.camera.projection(f.aspect);
    rays.orthographic = f.camera.orthographic;
    rays.reproject = rays.proj;
    if (history && f.options.reprojection) {
        rays.reproject = historyViewProj * glm::inverse(f.camera.view());
    }
    rays.options = f.options;
    rays.frameIndex = f.frameIndex;
    rays.levels = HiZPyramid::levelCount(f.width, f.height);
    rays.historyColour = history ? historyColour : 0;
    rays.historyDepth = history ? historyDepth : 0;
    rays.colour = f.colour;
    rays.depth = f.depth;
    rays.normalRoughness = f.normalRoughness;
    return rays;
}

bool halfResolution(const SsrFrame& f) {
    return f.options.resolution == SsrResolution::Half;
}

bool stepsView(const SsrFrame& f) {
    return f.options.debug == SsrDebug::Steps;
}

} // namespace

SsrPass::SsrPass()
    : mComposite(gl::Program::compute("ssr_composite.comp")),
      mCopyDepth(gl::Program::compute("copy_depth.comp")) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    mEmptyVao = gl::VertexArrayHandle(vao);
}

const gl::Program& SsrPass::traceProgram(const SsrOptions& o, bool fragment, bool resolve,
                                         bool composite) {
    // The define values are the enum's own (options.h takes them from ssr_interface.h).
    std::string defines = "#define METHOD " + std::to_string(int(o.method)) + "\n";
    if (o.debug == SsrDebug::Steps && !fragment) {
        defines += "#define DEBUG_STEPS 1\n";
    }
    if (resolve) {
        defines = "#define RESOLVE 1\n" + defines;
        if (composite) {
            defines += "#define COMPOSITE 1\n";
        }
    } else if (o.resolution == SsrResolution::Half) {
        defines += "#define HITS 1\n";
    }
    gl::Program& p = mPrograms[defines + (fragment ? "fragment" : "")];
    if (!p.name()) {
        // Variants compile on first use: most runs need one method only.
        p = fragment ? gl::Program::graphics("fullscreen.vert", "ssr_trace.glsl",
                                             defines + "#define FRAGMENT 1\n")
                     : gl::Program::compute("ssr_trace.glsl", defines);
    }
    return p;
}

void SsrPass::releaseHistory() {
    mHistoryColour = gl::Texture();
    mHistoryDepth = gl::Texture();
    mHistoryValid = false;
}

void SsrPass::beginFrame(const SsrFrame& f) {
    if (f.options.source != SsrSource::Previous) {
        releaseHistory();
    } else if (!mHistoryColour || mHistoryColour.width() != f.width ||
               mHistoryColour.height() != f.height) {
        // The first frame with the previous-frame source has no history yet: it marches this
        // frame's buffers.
        mHistoryColour = gl::Texture(GL_RGBA16F, f.width, f.height);
        mHistoryDepth = gl::Texture(GL_R32F, f.width, f.height);
        mHistoryValid = false;
    }
}

void SsrPass::addHiZBuild(FrameGraph& graph, const SsrFrame& f, SsrTargets& t,
                          const std::string& reason) {
    const int levels = HiZPyramid::levelCount(f.width, f.height);
    graph.addPass("hiz-build", reason, [&](PassBuilder& b) {
        b.read(f.depth);
        t.hiz = b.create("hi-z pyramid", {GL_R32F, f.width, f.height, 1, levels});
        ResourceId depth = f.depth;
        ResourceId out = t.hiz;
        const HiZPyramid* builder = &mHiZ;
        const GLuint history = useHistory(f) ? mHistoryDepth.name() : 0;
        const int w = f.width;
        const int h = f.height;
        return [=](PassContext& ctx) {
            builder->build(history ? history : ctx.texture(depth), ctx.texture(out), w, h);
        };
    });
}

void SsrPass::addTrace(FrameGraph& graph, const SsrFrame& f, SsrTargets& t,
                       const std::string& reason) {
    const Rays rays =
        raysOf(f, useHistory(f), mHistoryColour.name(), mHistoryDepth.name(), mHistoryViewProj);
    const bool half = halfResolution(f);
    graph.addPass("ssr-trace", reason, [&](PassBuilder& b) {
        b.read(f.colour);
        b.read(f.depth);
        b.read(f.normalRoughness);
        if (t.hiz >= 0) {
            b.read(t.hiz);
        }
        const int w = half ? std::max(1, f.width / 2) : f.width;
        const int h = half ? std::max(1, f.height / 2) : f.height;
        // Half resolution keeps hit positions (32-bit: a 16-bit uv is a pixel off at 1080p)
        // for ssr-resolve; full resolution the colours themselves.
        t.traced = half ? b.create("ssr hits", {GL_RGBA32F, w, h, 1, 1})
                        : b.create("ssr reflection", {GL_RGBA16F, w, h, 1, 1});
        t.reflection = t.traced;
        if (stepsView(f)) {
            t.steps = b.create(half ? "ssr trace steps" : "ssr steps", {GL_R32F, w, h, 1, 1});
        }
        // The steps view needs image stores: it always runs as compute.
        const bool fragment = f.options.stage == SsrStage::Fragment && !stepsView(f);
        const gl::Program* program = &traceProgram(f.options, fragment, false);
        const GLuint vao = mEmptyVao.get();
        const ResourceId out = t.traced;
        const ResourceId stepsOut = t.steps;
        const ResourceId pyramid = t.hiz;
        const GLenum format = half ? GL_RGBA32F : GL_RGBA16F;
        return [=](PassContext& ctx) {
            bind(*program, rays, ctx);
            glBindTextureUnit(SSR_TRACE_HIZ, pyramid >= 0 ? ctx.texture(pyramid) : 0);
            const TextureDesc& d = ctx.desc(out);
            if (fragment) {
                program->set("uOutSize", glm::ivec2(d.width, d.height));
                glBindFramebuffer(GL_FRAMEBUFFER, ctx.framebuffer({out}, -1));
                glViewport(0, 0, d.width, d.height);
                glDisable(GL_DEPTH_TEST);
                glDisable(GL_BLEND);
                glDisable(GL_CULL_FACE);
                glBindVertexArray(vao);
                glDrawArrays(GL_TRIANGLES, 0, 3);
                glBindVertexArray(0);
                glEnable(GL_DEPTH_TEST);
                glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
            } else {
                glBindImageTexture(SSR_TRACE_OUT_REFLECTION, ctx.texture(out), 0, GL_FALSE, 0,
                                   GL_WRITE_ONLY, format);
                if (stepsOut >= 0) {
                    glBindImageTexture(SSR_TRACE_OUT_STEPS, ctx.texture(stepsOut), 0, GL_FALSE, 0,
                                       GL_WRITE_ONLY, GL_R32F);
                }
                dispatchOver(d.width, d.height);
            }
            unbindUnits(SSR_TRACE_HITS);
        };
    });
}

namespace {

// The composite's own uniforms (ssr_composite.glsl), in either program that composites.
void setCompositeUniforms(const gl::Program& program, const SsrFrame& f) {
    program.set("uIntensity", f.options.intensity);
    program.set("uInvView", glm::inverse(f.camera.view()));
    program.set("uPlaneHeight", f.planeHeight);
    if (f.environment) {
        f.environment->bind(program, f.env);
    } else {
        program.set("uEnvIrradiance", ENV_IRRADIANCE_NONE);
    }
}

} // namespace

void SsrPass::addResolve(FrameGraph& graph, const SsrFrame& f, SsrTargets& t,
                         const std::string& reason) {
    const Rays rays =
        raysOf(f, useHistory(f), mHistoryColour.name(), mHistoryDepth.name(), mHistoryViewProj);
    // Resolving in the composite: the pass writes the lit colour with reflections, not them.
    const bool composite = f.resolveInComposite;
    graph.addPass(composite ? "ssr-composite" : "ssr-resolve", reason, [&](PassBuilder& b) {
        b.read(f.colour);
        b.read(f.depth);
        b.read(f.normalRoughness);
        b.read(t.traced);
        if (t.hiz >= 0) {
            b.read(t.hiz);
        }
        const ResourceId traceSteps = t.steps;
        if (traceSteps >= 0) {
            b.read(traceSteps);
            t.steps = b.create("ssr steps", {GL_R32F, f.width, f.height, 1, 1});
        }
        ResourceId out = -1;
        if (composite) {
            b.read(f.specularChroma);
            out = t.result = b.create("hdr + reflections", b.desc(f.colour));
        } else {
            out = t.reflection = b.create("ssr reflection", {GL_RGBA16F, f.width, f.height, 1, 1});
        }
        const gl::Program* program = &traceProgram(f.options, false, true, composite);
        const ResourceId stepsOut = t.steps;
        const ResourceId hits = t.traced;
        const ResourceId pyramid = t.hiz;
        const SsrFrame fr = f;
        return [=](PassContext& ctx) {
            bind(*program, rays, ctx);
            glBindTextureUnit(SSR_TRACE_HIZ, pyramid >= 0 ? ctx.texture(pyramid) : 0);
            glBindTextureUnit(SSR_TRACE_HITS, ctx.texture(hits));
            glBindTextureUnit(SSR_TRACE_TRACE_STEPS, traceSteps >= 0 ? ctx.texture(traceSteps) : 0);
            if (composite) {
                setCompositeUniforms(*program, fr);
                glBindTextureUnit(SSR_TRACE_BASE, ctx.texture(fr.colour));
                glBindTextureUnit(SSR_TRACE_SPECULAR_CHROMA, ctx.texture(fr.specularChroma));
            }
            glBindImageTexture(SSR_TRACE_OUT_REFLECTION, ctx.texture(out), 0, GL_FALSE, 0,
                               GL_WRITE_ONLY, GL_RGBA16F);
            if (stepsOut >= 0) {
                glBindImageTexture(SSR_TRACE_OUT_STEPS, ctx.texture(stepsOut), 0, GL_FALSE, 0,
                                   GL_WRITE_ONLY, GL_R32F);
            }
            dispatchOver(fr.width, fr.height);
            unbindUnits(SSR_TRACE_UNITS);
            if (composite) {
                EnvironmentLighting::unbind();
            }
        };
    });
}

void SsrPass::addComposite(FrameGraph& graph, const SsrFrame& f, SsrTargets& t,
                           const std::string& reason) {
    if (f.resolveInComposite) {
        addResolve(graph, f, t, reason); // as ssr-composite
        return;
    }
    graph.addPass("ssr-composite", reason, [&](PassBuilder& b) {
        b.read(f.colour);
        b.read(f.depth);
        b.read(f.normalRoughness);
        b.read(f.specularChroma);
        for (ResourceId r : {t.reflection, t.planar, t.steps}) {
            if (r >= 0) {
                b.read(r);
            }
        }
        t.result = b.create("hdr + reflections", b.desc(f.colour));
        const ResourceId out = t.result;
        const ResourceId refl = t.reflection;
        const ResourceId pl = t.planar;
        const ResourceId st = t.steps;
        const SsrFrame fr = f;
        const gl::Program* program = &mComposite;
        const glm::mat4 proj = f.camera.projection(f.aspect);
        return [=](PassContext& ctx) {
            program->use();
            setCompositeUniforms(*program, fr);
            program->set("uRoughnessCutoff", fr.options.roughnessCutoff);
            program->set("uView", int(fr.options.debug)); // SSR_VIEW_* (options.h)
            program->set("uUsePlanar", fr.options.method == SsrMethod::Planar ? 1 : 0);
            program->set("uHavePlanar", pl >= 0 ? 1 : 0);
            program->set("uInvProj", glm::inverse(proj));
            program->set("uOrthographic", fr.camera.orthographic ? 1 : 0);
            glBindTextureUnit(SSR_COMPOSITE_COLOUR, ctx.texture(fr.colour));
            glBindTextureUnit(SSR_COMPOSITE_REFLECTION, refl >= 0 ? ctx.texture(refl) : 0);
            glBindTextureUnit(SSR_COMPOSITE_NORMAL_ROUGHNESS, ctx.texture(fr.normalRoughness));
            glBindTextureUnit(SSR_COMPOSITE_SPECULAR_CHROMA, ctx.texture(fr.specularChroma));
            glBindTextureUnit(SSR_COMPOSITE_DEPTH, ctx.texture(fr.depth));
            glBindTextureUnit(SSR_COMPOSITE_PLANAR, pl >= 0 ? ctx.texture(pl) : 0);
            glBindTextureUnit(SSR_COMPOSITE_STEPS, st >= 0 ? ctx.texture(st) : 0);
            glBindImageTexture(SSR_COMPOSITE_OUT_COLOUR, ctx.texture(out), 0, GL_FALSE, 0,
                               GL_WRITE_ONLY, GL_RGBA16F);
            dispatchOver(fr.width, fr.height);
            unbindUnits(SSR_COMPOSITE_UNITS);
            EnvironmentLighting::unbind();
        };
    });
}

void SsrPass::addHistory(FrameGraph& graph, const SsrFrame& f, const SsrTargets& t,
                         const std::string& reason) {
    graph.addPass("ssr-history", reason, [&](PassBuilder& b) {
        b.read(t.result);
        b.read(f.depth);
        b.markOutput();
        const ResourceId colour = t.result;
        const ResourceId depth = f.depth;
        const gl::Program* copy = &mCopyDepth;
        gl::Texture* hc = &mHistoryColour;
        gl::Texture* hd = &mHistoryDepth;
        const glm::mat4 viewProj = f.camera.projection(f.aspect) * f.camera.view();
        const int w = f.width;
        const int h = f.height;
        return [=](PassContext& ctx) {
            glCopyImageSubData(ctx.texture(colour), GL_TEXTURE_2D, 0, 0, 0, 0, hc->name(),
                               GL_TEXTURE_2D, 0, 0, 0, 0, w, h, 1);
            copy->use();
            glBindTextureUnit(COPY_DEPTH_IN, ctx.texture(depth));
            glBindImageTexture(COPY_DEPTH_OUT, hd->name(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
            dispatchOver(w, h);
            unbindUnits(1);
            mHistoryViewProj = viewProj;
            mHistoryValid = true;
        };
    });
}

} // namespace cliphud
