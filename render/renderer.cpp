#include "render/renderer.h"

#include <algorithm>

namespace cliphud {
namespace {

// What the shadow passes may fall on: the visible draws' world bounds.
ShadowReceivers shadowReceivers(const Scene& scene, const GpuScene& gpu, const CullResult& cull,
                                const glm::vec3& eye) {
    ShadowReceivers r;
    r.eye = eye;
    r.visible.reserve(cull.visibleDraws.size());
    for (int i : cull.visibleDraws) {
        const GpuDraw& d = gpu.draws()[std::size_t(i)];
        r.visible.push_back(
            scene.primitiveWorldBounds(std::size_t(d.node), std::size_t(d.meshPrimitive)));
    }
    return r;
}

} // namespace

float reflectionPlaneHeight(const Scene& scene, float roughnessCutoff) {
    // The widest flat, horizontal, reflective primitive is the road: its height is the plane.
    float bestArea = -1.0f;
    float height = 0.0f;
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (node.mesh < 0 || node.lodLevel > 0) {
            continue; // an object's coarser levels stand where its finest does
        }
        const Mesh& mesh = scene.meshes[std::size_t(node.mesh)];
        for (std::size_t i = 0; i < mesh.primitives.size(); ++i) {
            const Primitive& p = mesh.primitives[i];
            if (p.material < 0 ||
                !materialReflects(scene.materials[std::size_t(p.material)], roughnessCutoff)) {
                continue;
            }
            Bounds b = scene.primitiveWorldBounds(n, i);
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

Renderer::Lit Renderer::addScene(FrameGraph& graph, const FrameInput& in, const ForwardFrame& ff,
                                 const CullResult& cull) {
    ForwardOutputs fwd = mForward.add(graph, ff, cull, mPlan.reason("forward"));
    if (mPlan.runs("deferred-lighting")) {
        if (!mDeferredLighting) {
            mDeferredLighting = std::make_unique<DeferredLightingPass>();
        }
        mDeferredLighting->add(graph, ff, fwd, mPlan.reason("deferred-lighting"));
    } else {
        mDeferredLighting.reset(); // forward shading holds no deferred program
    }
    if (mPlan.runs("forward-blend")) {
        mForward.addTransmission(graph, ff, cull, fwd, -1, mPlan.reason("forward-blend"));
    }
    if (mPlan.runs("transmission-copy")) {
        if (!mTransmissionCopy) {
            mTransmissionCopy = std::make_unique<TransmissionCopyPass>();
        }
        const ResourceId copy =
            mTransmissionCopy->add(graph, fwd.colour, mPlan.reason("transmission-copy"));
        mForward.addTransmission(graph, ff, cull, fwd, copy, mPlan.reason("transmission"));
    }
    Lit lit{fwd.colour, fwd.depth, fwd.normalRoughness, fwd.specularChroma};
    if (mPlan.runs("msaa-resolve")) {
        ResolvedTargets r =
            mResolve.add(graph, fwd.colour, fwd.depth, fwd.normalRoughness, fwd.specularChroma,
                         mPlan.samples, in.options->render.msaaDepth, mPlan.reason("msaa-resolve"));
        lit = {r.colour, r.depth, r.normalRoughness, r.specularChroma};
    }
    return lit;
}

ResourceId Renderer::addReflections(FrameGraph& graph, const FrameInput& in, const ForwardFrame& ff,
                                    const Lit& lit) {
    SsrFrame sf;
    sf.options = in.options->ssr;
    sf.colour = lit.colour;
    sf.depth = lit.depth;
    sf.normalRoughness = lit.normals;
    sf.specularChroma = lit.specularChroma;
    sf.camera = in.camera;
    sf.aspect = ff.aspect;
    sf.width = ff.width;
    sf.height = ff.height;
    sf.frameIndex = mFrame;
    sf.planeHeight = reflectionPlaneHeight(*in.scene, sf.options.roughnessCutoff);
    sf.scene = in.scene;
    sf.environment = &mEnvironment;
    sf.env = in.options->env;
    sf.resolveInComposite = mPlan.resolveInComposite;
    mSsr.beginFrame(sf);

    SsrTargets t;
    if (mPlan.runs("forward-planar")) {
        ForwardFrame mf = ff;
        mf.mirrored = true;
        mf.mirrorHeight = sf.planeHeight;
        mf.writeNormals = false;
        mf.deferDirect = false; // no deferred-lighting runs for the mirrored view
        mf.samples = 1;
        mf.clusters = nullptr;
        if (mPlan.runs("light-cull-planar") && mLightCull) {
            // The mirrored view sees other parts of the scene from another eye: its own grid.
            LightClusters& clusters = mLightCull->planar();
            clusters.prepare(mPacked, in.camera.view() * mirrorAboutHeight(sf.planeHeight),
                             in.camera.projection(ff.aspect), in.camera.orthographic,
                             in.camera.zNear, in.camera.zFar, {ff.width, ff.height},
                             kLightClusterGrid);
            clusters.add(graph, mLightCull->program(), mLights, "light-cull-planar",
                         mPlan.reason("light-cull-planar"));
            mf.clusters = &clusters;
        }
        const glm::mat4 viewProj = in.camera.projection(ff.aspect) * in.camera.view();
        // Kept as a member: the pass reads it when the graph runs.
        mMirroredCull = cullDraws(*in.scene, *in.gpu, viewProj * mirrorAboutHeight(sf.planeHeight),
                                  in.camera.zFar <= 0.0f, ff.culling, &mLod);
        t.planar = mForward
                       .add(graph, mf, mMirroredCull,
                            mPlan.reason("forward-planar") +
                                " (y = " + std::to_string(sf.planeHeight).substr(0, 5) + ")",
                            "forward-planar")
                       .colour;
    }
    if (mPlan.runs("hiz-build")) {
        mSsr.addHiZBuild(graph, sf, t, mPlan.reason("hiz-build"));
    }
    if (mPlan.runs("ssr-trace")) {
        mSsr.addTrace(graph, sf, t, mPlan.reason("ssr-trace"));
    }
    if (mPlan.runs("ssr-resolve")) {
        mSsr.addResolve(graph, sf, t, mPlan.reason("ssr-resolve"));
    }
    mSsr.addComposite(graph, sf, t, mPlan.reason("ssr-composite"));
    if (mPlan.runs("ssr-history")) {
        mSsr.addHistory(graph, sf, t, mPlan.reason("ssr-history"));
    }
    return t.result;
}

void Renderer::render(const FrameInput& in) {
    const Options& options = *in.options;
    const RenderTarget& target = in.target;
    if (target.width <= 0 || target.height <= 0) {
        return; // a minimised window: nothing to draw into
    }
    const float aspect = float(target.width) / float(target.height);
    const glm::mat4 proj = in.camera.projection(aspect);
    const bool culling = options.render.culling;
    mLod.choose(*in.scene, *in.gpu, in.camera.view(), proj, options.render.lod,
                options.render.lodScale);
    CullResult cull = cullDraws(*in.scene, *in.gpu, proj * in.camera.view(), in.camera.zFar <= 0.0f,
                                culling, &mLod);
    PlanView view;
    view.visibleMaterials = &cull.visibleMaterials;
    view.trackedObjects = in.overlay ? in.trackedObjects : 0;
    view.occlusionProbes =
        in.occlusionProbes && in.occlusionResults ? long(in.occlusionProbes->size()) : 0;
    view.deviceMaxSamples = mMaxSamples;
    view.environmentFile = in.environmentFile;
    view.environmentHeld = mEnvironment.held();
    std::vector<GpuLight> lights = packLights(*in.scene, options.lights);
    ShadowSelection shadows = chooseShadowCasters(*in.scene, options.shadows);
    findReceivers(shadows, lights, shadowReceivers(*in.scene, *in.gpu, cull, in.camera.eye),
                  options.shadows);
    view.shadows = &shadows;
    mPlan = planFrame(*in.scene, options, view);
    if (!mPlan.environment.present()) {
        mEnvironment.release(); // env.source=none: no environment textures at all
    }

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
    ff.culling = culling;
    ff.writeNormals = mPlan.ssr;
    ff.transmission = mPlan.runs("transmission");
    ff.deferDirect = mPlan.deferredLighting;
    ff.roughnessCutoff = options.ssr.roughnessCutoff;
    ff.pointSize = std::max(1.0f, options.render.pointSize * float(target.height) / 720.0f);
    ff.environment = &mEnvironment;
    ff.env = options.env;
    const bool shadowed = mPlan.runs("shadow-cascades") || mPlan.runs("shadow-spots");
    if (shadowed) {
        if (!mShadows) {
            mShadows = std::make_unique<ShadowMaps>();
        }
        // Writes each casting light's shadow record into its cone.z.
        mShadows->prepare(
            layoutShadows(shadows, lights, in.camera, aspect, options.shadows, in.scene->bounds()),
            &mLod);
    } else if (mShadows) {
        mShadows->release(); // no casting light: no shadow texture held
    }
    ff.shadows = shadowed ? mShadows.get() : nullptr;
    mPacked = std::move(lights);
    mLights.upload(mPacked);
    ff.lights = &mLights;
    if (mPlan.lightCulling) {
        if (!mLightCull) {
            mLightCull = std::make_unique<LightCullPass>();
        }
        LightClusters& clusters = mLightCull->main();
        clusters.prepare(mPacked, in.camera.view(), proj, in.camera.orthographic, in.camera.zNear,
                         in.camera.zFar, {target.width, target.height}, kLightClusterGrid);
        clusters.add(graph, mLightCull->program(), mLights, "light-cull",
                     mPlan.reason("light-cull"));
        ff.clusters = &clusters;
    } else {
        mLightCull.reset(); // a scene with few lights holds no cluster buffers
    }
    if (mPlan.runs("deform")) {
        if (!mDeform) {
            mDeform = std::make_unique<DeformPass>();
        }
        mDeform->add(graph, *in.scene, *in.gpu, mPlan.reason("deform"));
    }
    if (mPlan.runs("env-prefilter")) {
        graph.addPass("env-prefilter", mPlan.reason("env-prefilter"), [&](PassBuilder& b) {
            b.markOutput(); // its textures live outside the graph, for every later frame
            EnvironmentRequest request = mPlan.environment;
            return [this, request](PassContext&) { mEnvironment.update(request); };
        });
    }
    if (shadowed) {
        mShadows->addPasses(graph, *in.scene, *in.gpu, options.shadows.depthBias,
                            mPlan.reason("shadow-cascades"), mPlan.reason("shadow-spots"));
    }
    const Lit lit = addScene(graph, in, ff, cull);

    ResourceId colour = lit.colour;
    if (mPlan.ssr) {
        colour = addReflections(graph, in, ff, lit);
    } else {
        mSsr.releaseHistory();
    }
    if (mPlan.runs("bloom")) {
        if (!mBloom) {
            mBloom = std::make_unique<BloomPass>();
        }
        colour = mBloom->add(graph, colour, options.bloom, mPlan.reason("bloom"));
    }
    ResourceId display =
        mTonemap.add(graph, colour, options.render.exposure, mPlan.reason("tonemap"));
    mPresent.add(graph, display, output, mPlan.reason("present"));
    if (mPlan.runs("overlay-occlusion")) {
        mOcclusion.add(graph, lit.depth, proj, *in.occlusionProbes, *in.occlusionResults,
                       mPlan.reason("overlay-occlusion"));
    }
    if (mPlan.runs("overlay")) {
        graph.addPass("overlay", mPlan.reason("overlay"), [&](PassBuilder& b) {
            b.write(output);
            b.markOutput();
            OverlayDraw draw = in.overlay;
            RenderTarget t = target;
            return [draw, t](PassContext&) { draw(t); };
        });
    }
    addReadback(graph, in);
    graph.compile();

    const bool timing = options.stats.timing;
    if (timing && !mTimer) {
        mTimer = std::make_unique<PassTimer>(chooseTimerClock());
    }
    graph.execute(mPool, timing ? mTimer.get() : nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glUseProgram(0);
    recordStats(graph, in, cull, timing);
}

void Renderer::addReadback(FrameGraph& graph, const FrameInput& in) {
    if (!in.readback) {
        return;
    }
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
                    // Depth reads as one float per texel; spread to RGBA so every readback has
                    // the same layout (depth in r).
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

void Renderer::recordStats(const FrameGraph& graph, const FrameInput& in, const CullResult& cull,
                           bool timing) {
    mStats = FrameStats();
    mStats.frame = mFrame++;
    mStats.sceneSeconds = in.sceneSeconds;
    mStats.width = in.target.width;
    mStats.height = in.target.height;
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
    mStats.environmentBytes = mEnvironment.byteSize();
    if (mShadows) {
        mStats.shadowBytes = mShadows->byteSize();
        mStats.shadowTextures = mShadows->textureCount();
        mStats.shadowViews =
            int(mShadows->layout().cascades.size() + mShadows->layout().spots.size());
        mStats.spotsWithoutTile = mShadows->layout().skippedSpots;
    }
    mStats.drawsVisible = int(cull.visibleDraws.size());
    mStats.drawsCulled = cull.culled;
    mStats.instanceBytes = in.gpu->instanceBytes();
    for (int i : cull.visibleDraws) {
        const InstanceRange& r = cull.ranges[std::size_t(i)];
        mStats.instancesDrawn += r.count();
        const GpuPrimitive& p =
            in.gpu->primitives()[std::size_t(in.gpu->draws()[std::size_t(i)].primitive)];
        if (p.mode == GL_TRIANGLES) {
            mStats.trianglesDrawn += long(p.count / 3) * (r.first < 0 ? 1 : r.count());
        }
    }
    const LodCounts lod = mLod.counts();
    mStats.lodObjects = lod.objects;
    mStats.lodCoarser = lod.coarser;
    mStats.lodHidden = lod.hidden;
    mStats.lightCount = mLights.count();
    mStats.lightBufferBytes = mLights.byteSize();
    if (mLightCull) {
        const LightClusters& c = mLightCull->main();
        mStats.clusterBufferBytes =
            c.byteSize() + (mPlan.runs("light-cull-planar") ? mLightCull->planar().byteSize() : 0);
        mStats.clusterIndicesDropped = c.droppedLastFrame();
    }
    if (mPlan.runs("deform") && in.gpu->deformation() != nullptr) {
        mStats.deformedDraws = int(in.gpu->deformation()->draws().size());
        mStats.deformedVertices = in.gpu->deformation()->vertexCount();
        mStats.deformBufferBytes = in.gpu->deformation()->byteSize();
    }
}

} // namespace cliphud
