#include "render/passes/ssr_pass.h"

#include "render/passes/compute_dispatch.h"

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

int debugView(const Settings& s) {
    const std::string& v = s.getChoice("ssr.debug");
    return v == "reflection"   ? 1
           : v == "confidence" ? 2
           : v == "steps"      ? 3
           : v == "difference" ? 4
                               : 0;
}

} // namespace

SsrMethod ssrMethodFromSettings(const Settings& settings) {
    const std::string& m = settings.getChoice("ssr.method");
    if (m == "linear") {
        return SsrMethod::Linear;
    }
    if (m == "refine") {
        return SsrMethod::Refine;
    }
    if (m == "dda") {
        return SsrMethod::Dda;
    }
    if (m == "hiz") {
        return SsrMethod::HiZ;
    }
    return SsrMethod::Planar;
}

SsrPass::SsrPass()
    : mComposite(gl::Program::compute("ssr_composite.comp")),
      mCopyDepth(gl::Program::compute("copy_depth.comp")) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    mEmptyVao = gl::VertexArrayHandle(vao);
}

const gl::Program& SsrPass::program(const std::string& defines, bool fragment) {
    gl::Program& p = mPrograms[defines + (fragment ? "fragment" : "")];
    if (!p.name()) {
        // Variants compile on first use: most runs need one method only.
        p = fragment ? gl::Program::graphics("fullscreen.vert", "ssr_trace.glsl",
                                             defines + "#define FRAGMENT 1\n")
                     : gl::Program::compute("ssr_trace.glsl", defines);
    }
    return p;
}

const gl::Program& SsrPass::traceProgram(SsrMethod method, bool steps, bool fragment, bool hits) {
    std::string defines = "#define METHOD " + std::to_string(int(method) + 1) + "\n";
    if (steps && !fragment) {
        defines += "#define DEBUG_STEPS 1\n";
    }
    if (hits) {
        defines += "#define HITS 1\n";
    }
    return program(defines, fragment);
}

void SsrPass::releaseHistory() {
    mHistoryColour = gl::Texture();
    mHistoryDepth = gl::Texture();
    mHistoryValid = false;
}

ResourceId SsrPass::add(FrameGraph& graph, const SsrFrame& f, const Settings& settings,
                        ForwardPass& forward, const std::string& reason) {
    const SsrMethod method = ssrMethodFromSettings(settings);
    const int view = debugView(settings);
    const bool planarNeeded = method == SsrMethod::Planar || view == 4;
    const bool traceNeeded = method != SsrMethod::Planar;
    const bool previous = settings.getChoice("ssr.source") == "previous";
    const bool half = settings.getChoice("ssr.resolution") == "half";
    const glm::mat4 proj = f.camera.projection(f.aspect);
    const glm::mat4 viewMatrix = f.camera.view();

    if (!previous) {
        releaseHistory();
    } else if (!mHistoryColour || mHistoryColour.width() != f.width ||
               mHistoryColour.height() != f.height) {
        mHistoryColour = gl::Texture(GL_RGBA16F, f.width, f.height);
        mHistoryDepth = gl::Texture(GL_R32F, f.width, f.height);
        mHistoryValid = false;
    }
    // The first frame with `previous` has no history yet: it marches this frame's buffers.
    const bool useHistory = previous && mHistoryValid;

    ResourceId planar = -1;
    if (planarNeeded) {
        ForwardFrame mf = f.forward;
        mf.mirrored = true;
        mf.mirrorHeight = f.planeHeight;
        mf.writeNormals = false;
        mf.samples = 1;
        planar = forward
                     .add(graph, mf, *f.mirroredCull,
                          "planar reference: the scene mirrored about y = " +
                              std::to_string(f.planeHeight).substr(0, 5),
                          "forward-planar")
                     .colour;
    }

    ResourceId hiz = -1;
    if (traceNeeded && method == SsrMethod::HiZ) {
        const int levels = HiZPyramid::levelCount(f.width, f.height);
        graph.addPass("hiz-build", "ssr.method=hiz: closest-depth pyramid", [&](PassBuilder& b) {
            b.read(f.depth);
            hiz = b.create("hi-z pyramid", {GL_R32F, f.width, f.height, 1, levels});
            ResourceId depth = f.depth;
            ResourceId out = hiz;
            const HiZPyramid* builder = &mHiZ;
            const gl::Texture* historyDepth = useHistory ? &mHistoryDepth : nullptr;
            return [=](PassContext& ctx) {
                builder->build(historyDepth ? historyDepth->name() : ctx.texture(depth),
                               ctx.texture(out), f.width, f.height);
            };
        });
    }

    ResourceId reflection = -1;
    ResourceId steps = -1;
    if (traceNeeded) {
        glm::mat4 reproject = proj;
        if (useHistory && settings.getBool("ssr.reprojection")) {
            reproject = mHistoryViewProj * glm::inverse(viewMatrix);
        }
        const gl::Texture* hc = useHistory ? &mHistoryColour : nullptr;
        const gl::Texture* hd = useHistory ? &mHistoryDepth : nullptr;
        const int levels = HiZPyramid::levelCount(f.width, f.height);
        struct Params {
            int maxSteps;
            float stepSize, stride, thickness, maxDistance, edgeFade, facingFade, cutoff, jitter;
        } pr{settings.getInt("ssr.maxSteps"),      settings.getFloat("ssr.stepSize"),
             settings.getFloat("ssr.stride"),      settings.getFloat("ssr.thickness"),
             settings.getFloat("ssr.maxDistance"), settings.getFloat("ssr.edgeFade"),
             settings.getFloat("ssr.facingFade"),  settings.getFloat("ssr.roughnessCutoff"),
             settings.getFloat("ssr.jitter")};
        const SsrFrame fr = f;
        // What the trace and the resolve share: the rays' parameters and the marched buffers.
        auto bindCommon = [=](const gl::Program* program, PassContext& ctx) {
            program->use();
            program->set("uProj", proj);
            program->set("uInvProj", glm::inverse(proj));
            program->set("uReproject", reproject);
            program->set("uInvReproject", glm::inverse(reproject));
            program->set("uMaxSteps", pr.maxSteps);
            program->set("uStepSize", pr.stepSize);
            program->set("uStride", pr.stride);
            program->set("uThickness", pr.thickness);
            program->set("uMaxDistance", pr.maxDistance);
            program->set("uEdgeFade", pr.edgeFade);
            program->set("uFacingFade", pr.facingFade);
            program->set("uRoughnessCutoff", pr.cutoff);
            program->set("uJitter", pr.jitter);
            program->set("uFrame", fr.frameIndex);
            program->set("uHiZLevels", levels);
            glBindTextureUnit(0, hc ? hc->name() : ctx.texture(fr.colour));
            glBindTextureUnit(1, hd ? hd->name() : ctx.texture(fr.depth));
            glBindTextureUnit(2, ctx.texture(fr.normalRoughness));
            glBindTextureUnit(3, ctx.texture(fr.depth));
        };
        ResourceId traced = -1;
        graph.addPass("ssr-trace", reason, [&](PassBuilder& b) {
            b.read(f.colour);
            b.read(f.depth);
            b.read(f.normalRoughness);
            if (hiz >= 0) {
                b.read(hiz);
            }
            int w = half ? std::max(1, f.width / 2) : f.width;
            int h = half ? std::max(1, f.height / 2) : f.height;
            // Half resolution keeps hit positions (32-bit: a 16-bit uv is a pixel off at 1080p)
            // for ssr-resolve; full resolution the colours themselves.
            traced = half ? b.create("ssr hits", {GL_RGBA32F, w, h, 1, 1})
                          : b.create("ssr reflection", {GL_RGBA16F, w, h, 1, 1});
            if (view == 3) {
                steps = b.create(half ? "ssr trace steps" : "ssr steps", {GL_R32F, w, h, 1, 1});
            }
            // The steps view needs image stores: it always runs as compute.
            const bool fragment = settings.getChoice("ssr.stage") == "fragment" && view != 3;
            const gl::Program* program = &traceProgram(method, view == 3, fragment, half);
            GLuint vao = mEmptyVao.get();
            ResourceId out = traced;
            ResourceId stepsOut = steps;
            ResourceId pyramid = hiz;
            const GLenum format = half ? GL_RGBA32F : GL_RGBA16F;
            return [=](PassContext& ctx) {
                bindCommon(program, ctx);
                glBindTextureUnit(4, pyramid >= 0 ? ctx.texture(pyramid) : 0);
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
                    glBindImageTexture(0, ctx.texture(out), 0, GL_FALSE, 0, GL_WRITE_ONLY, format);
                    if (stepsOut >= 0) {
                        glBindImageTexture(1, ctx.texture(stepsOut), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                                           GL_R32F);
                    }
                    dispatchOver(d.width, d.height);
                }
                unbindUnits(5);
            };
        });
        reflection = traced;
        if (half) {
            graph.addPass(
                "ssr-resolve", "ssr.resolution=half: each pixel's hit from its neighbours'",
                [&](PassBuilder& b) {
                    b.read(f.colour);
                    b.read(f.depth);
                    b.read(f.normalRoughness);
                    b.read(traced);
                    if (hiz >= 0) {
                        b.read(hiz);
                    }
                    ResourceId traceSteps = steps;
                    if (traceSteps >= 0) {
                        b.read(traceSteps);
                        steps = b.create("ssr steps", {GL_R32F, f.width, f.height, 1, 1});
                    }
                    reflection = b.create("ssr reflection", {GL_RGBA16F, f.width, f.height, 1, 1});
                    std::string defines = "#define RESOLVE 1\n#define METHOD " +
                                          std::to_string(int(method) + 1) + "\n";
                    if (traceSteps >= 0) {
                        defines += "#define DEBUG_STEPS 1\n";
                    }
                    const gl::Program* program = &this->program(defines, false);
                    ResourceId stepsOut = steps;
                    ResourceId hits = traced;
                    ResourceId out = reflection;
                    ResourceId pyramid = hiz;
                    return [=](PassContext& ctx) {
                        bindCommon(program, ctx);
                        glBindTextureUnit(4, pyramid >= 0 ? ctx.texture(pyramid) : 0);
                        glBindTextureUnit(5, ctx.texture(hits));
                        glBindTextureUnit(6, traceSteps >= 0 ? ctx.texture(traceSteps) : 0);
                        glBindImageTexture(0, ctx.texture(out), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                                           GL_RGBA16F);
                        if (stepsOut >= 0) {
                            glBindImageTexture(1, ctx.texture(stepsOut), 0, GL_FALSE, 0,
                                               GL_WRITE_ONLY, GL_R32F);
                        }
                        dispatchOver(fr.width, fr.height);
                        unbindUnits(7);
                    };
                });
        }
    }

    ResourceId result = -1;
    graph.addPass("ssr-composite",
                  view != 0 ? "ssr.debug=" + settings.getChoice("ssr.debug")
                            : "adds reflections weighted by Fresnel and roughness",
                  [&](PassBuilder& b) {
                      b.read(f.colour);
                      b.read(f.depth);
                      b.read(f.normalRoughness);
                      if (reflection >= 0) {
                          b.read(reflection);
                      }
                      if (planar >= 0) {
                          b.read(planar);
                      }
                      if (steps >= 0) {
                          b.read(steps);
                      }
                      result = b.create("hdr + reflections", b.desc(f.colour));
                      ResourceId out = result;
                      ResourceId refl = reflection;
                      ResourceId pl = planar;
                      ResourceId st = steps;
                      SsrFrame fr = f;
                      const gl::Program* program = &mComposite;
                      float intensity = settings.getFloat("ssr.intensity");
                      float cutoff = settings.getFloat("ssr.roughnessCutoff");
                      bool usePlanar = method == SsrMethod::Planar;
                      SkyParameters sky = skyParameters(*f.forward.scene);
                      return [=](PassContext& ctx) {
                          program->use();
                          program->set("uIntensity", intensity);
                          program->set("uRoughnessCutoff", cutoff);
                          program->set("uView", view);
                          program->set("uUsePlanar", usePlanar ? 1 : 0);
                          program->set("uHavePlanar", pl >= 0 ? 1 : 0);
                          program->set("uInvProj", glm::inverse(proj));
                          program->set("uInvView", glm::inverse(viewMatrix));
                          program->set("uPlaneHeight", fr.planeHeight);
                          program->set("uSkyZenith", sky.zenith);
                          program->set("uSkyHorizon", sky.horizon);
                          program->set("uSunDirection", sky.sunDirection);
                          program->set("uSunRadiance", sky.sunRadiance);
                          glBindTextureUnit(0, ctx.texture(fr.colour));
                          glBindTextureUnit(1, refl >= 0 ? ctx.texture(refl) : 0);
                          glBindTextureUnit(2, ctx.texture(fr.normalRoughness));
                          glBindTextureUnit(3, ctx.texture(fr.depth));
                          glBindTextureUnit(4, pl >= 0 ? ctx.texture(pl) : 0);
                          glBindTextureUnit(5, st >= 0 ? ctx.texture(st) : 0);
                          glBindImageTexture(0, ctx.texture(out), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                                             GL_RGBA16F);
                          dispatchOver(fr.width, fr.height);
                          unbindUnits(6);
                      };
                  });

    if (previous) {
        graph.addPass("ssr-history", "ssr.source=previous: keeps this frame for the next",
                      [&](PassBuilder& b) {
                          b.read(result);
                          b.read(f.depth);
                          b.markOutput();
                          ResourceId colour = result;
                          ResourceId depth = f.depth;
                          const gl::Program* copy = &mCopyDepth;
                          gl::Texture* hc = &mHistoryColour;
                          gl::Texture* hd = &mHistoryDepth;
                          glm::mat4 viewProj = proj * viewMatrix;
                          int w = f.width;
                          int h = f.height;
                          return [=](PassContext& ctx) {
                              glCopyImageSubData(ctx.texture(colour), GL_TEXTURE_2D, 0, 0, 0, 0,
                                                 hc->name(), GL_TEXTURE_2D, 0, 0, 0, 0, w, h, 1);
                              copy->use();
                              glBindTextureUnit(0, ctx.texture(depth));
                              glBindImageTexture(0, hd->name(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                                                 GL_R32F);
                              dispatchOver(w, h);
                              unbindUnits(1);
                              mHistoryViewProj = viewProj;
                              mHistoryValid = true;
                          };
                      });
    }
    return result;
}

} // namespace cliphud
