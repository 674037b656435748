#include "render/renderer.h"

#include <algorithm>

namespace cliphud {

float reflectionPlaneHeight(const Scene& scene, const Settings& settings) {
    // The widest flat, horizontal, reflective primitive is the road: its height is the plane.
    const float cutoff = settings.getFloat("ssr.roughnessCutoff");
    float bestArea = -1.0f;
    float height = 0.0f;
    for (const Node& node : scene.nodes) {
        if (node.mesh < 0) {
            continue;
        }
        for (const Primitive& p : scene.meshes[std::size_t(node.mesh)].primitives) {
            if (p.material < 0 ||
                !materialReflects(scene.materials[std::size_t(p.material)], cutoff)) {
                continue;
            }
            Bounds b = p.bounds.transformed(node.world);
            glm::vec3 e = b.max - b.min;
            float area = e.x * e.z;
            if (!b.empty && e.y < 1e-3f * std::max(1.0f, std::max(e.x, e.z)) && area > bestArea) {
                bestArea = area;
                height = b.centre().y;
            }
        }
    }
    return height;
}

Renderer::Renderer() {
    // Every multisampled target kind must take the sample count: the smallest limit wins.
    GLint colour = 1;
    GLint depth = 1;
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &colour);
    glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth);
    mMaxSamples = std::max(1, std::min(colour, depth));
}

void Renderer::render(const FrameInput& in) {
    const Settings& settings = *in.settings;
    const RenderTarget& target = in.target;
    if (target.width <= 0 || target.height <= 0) {
        return; // a minimised window: nothing to draw into
    }
    const float aspect = float(target.width) / float(target.height);
    const bool culling = settings.getBool("render.culling");
    const glm::mat4 proj = in.camera.projection(aspect);
    const bool infiniteFar = in.camera.zFar <= 0.0f;
    CullResult cull = cullDraws(*in.scene, *in.gpu, proj * in.camera.view(), infiniteFar, culling);
    mPlan = planFrame(*in.scene, settings, &cull.visibleMaterials,
                      in.overlay ? in.trackedObjects : 0, mMaxSamples);

    FrameGraph graph;
    ResourceId output = graph.importTarget("output", {GL_RGBA8, target.width, target.height, 1, 1},
                                           0, target.framebuffer);
    ForwardFrame ff;
    ff.scene = in.scene;
    ff.gpu = in.gpu;
    ff.camera = in.camera;
    ff.aspect = aspect;
    ff.width = target.width;
    ff.height = target.height;
    ff.samples = mPlan.samples;
    ff.culling = settings.getBool("render.culling");
    ff.writeNormals = mPlan.ssr;
    ff.roughnessCutoff = settings.getFloat("ssr.roughnessCutoff");
    ForwardOutputs fwd = mForward.add(graph, ff, cull, mPlan.reason("forward"));

    ResourceId colour = fwd.colour;
    ResourceId depth = fwd.depth;
    ResourceId normals = fwd.normalRoughness;
    if (mPlan.samples > 1) {
        ResolvedTargets r = mResolve.add(
            graph, fwd.colour, fwd.depth, fwd.normalRoughness, mPlan.samples,
            msaaDepthMode(settings.getChoice("render.msaaDepth")), mPlan.reason("msaa-resolve"));
        colour = r.colour;
        depth = r.depth;
        normals = r.normalRoughness;
    }
    CullResult mirroredCull;
    if (mPlan.ssr) {
        SsrFrame sf;
        sf.colour = colour;
        sf.depth = depth;
        sf.normalRoughness = normals;
        sf.camera = in.camera;
        sf.aspect = aspect;
        sf.width = target.width;
        sf.height = target.height;
        sf.frameIndex = mFrame;
        sf.planeHeight = reflectionPlaneHeight(*in.scene, settings);
        sf.forward = ff;
        mirroredCull = cullDraws(*in.scene, *in.gpu,
                                 proj * in.camera.view() * mirrorAboutHeight(sf.planeHeight),
                                 infiniteFar, culling);
        sf.mirroredCull = &mirroredCull;
        colour = mSsr.add(graph, sf, settings, mForward, mPlan.reason("ssr"));
    } else {
        mSsr.releaseHistory();
    }
    ResourceId display =
        mTonemap.add(graph, colour, settings.getFloat("render.exposure"), mPlan.reason("tonemap"));
    mPresent.add(graph, display, output, mPlan.reason("present"));
    if (mPlan.overlayOcclusion && in.occlusionProbes && in.occlusionResults &&
        !in.occlusionProbes->empty()) {
        mOcclusion.add(graph, depth, proj, *in.occlusionProbes, *in.occlusionResults,
                       mPlan.reason("overlay-occlusion"));
    }
    if (mPlan.overlay) {
        graph.addPass("overlay", mPlan.reason("overlay"), [&](PassBuilder& b) {
            b.write(output);
            b.markOutput();
            OverlayDraw draw = in.overlay;
            RenderTarget t = target;
            return [draw, t](PassContext&) { draw(t); };
        });
    }
    if (in.readback) {
        std::vector<std::pair<ResourceId, std::vector<float>*>> wanted;
        for (auto& [name, data] : *in.readback) {
            data.clear();
            ResourceId id = graph.find(name);
            if (id >= 0) {
                wanted.emplace_back(id, &data);
            }
        }
        graph.addPass("readback", "requested by the caller", [&](PassBuilder& b) {
            for (auto& w : wanted) {
                b.read(w.first);
            }
            b.markOutput();
            return [wanted](PassContext& ctx) {
                for (const auto& [id, data] : wanted) {
                    const TextureDesc& d = ctx.desc(id);
                    if (d.samples > 1) {
                        continue; // multisampled: no image to read; the caller sees it empty
                    }
                    const std::size_t texels = std::size_t(d.width) * std::size_t(d.height);
                    data->resize(texels * 4);
                    if (d.format == GL_DEPTH_COMPONENT32F) {
                        // Depth reads as one float per texel; spread to RGBA so every readback
                        // has the same layout (depth in r).
                        std::vector<float> values(texels);
                        glGetTextureImage(ctx.texture(id), 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                                          GLsizei(values.size() * sizeof(float)), values.data());
                        for (std::size_t i = 0; i < texels; ++i) {
                            (*data)[i * 4] = values[i];
                        }
                        continue;
                    }
                    glGetTextureImage(ctx.texture(id), 0, GL_RGBA, GL_FLOAT,
                                      GLsizei(data->size() * sizeof(float)), data->data());
                }
            };
        });
    }
    graph.compile();

    bool timing = settings.getBool("stats.timing");
    if (timing && !mTimer) {
        mTimer = std::make_unique<PassTimer>(chooseTimerClock());
    }
    graph.execute(mPool, timing ? mTimer.get() : nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glUseProgram(0);

    mStats = FrameStats();
    mStats.frame = mFrame++;
    mStats.sceneSeconds = in.sceneSeconds;
    mStats.width = target.width;
    mStats.height = target.height;
    mStats.clock = timing ? timerClockName(mTimer->clock()) : "";
    mStats.passes = graph.passes();
    for (const TargetRecord& t : graph.targets()) {
        if (!t.imported && t.firstPass >= 0) {
            mStats.targets.push_back(t);
        }
    }
    mStats.transientPeakBytes = graph.peakTransientBytes();
    mPool.endFrame();
    mStats.poolBytes = mPool.byteSize() + mSsr.historyBytes();
    mStats.textureBytes = in.gpu->textureBytes();
    mStats.drawsVisible = int(cull.visibleDraws.size());
    mStats.drawsCulled = cull.culled;
}

} // namespace cliphud
