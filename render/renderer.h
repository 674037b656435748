#pragma once
// Renders one frame of a scene into a RenderTarget of the current GL context. Each frame it
// plans which passes the scene and options call for (frame_plan.h), adds exactly those to a
// frame graph (one function per pass), culls what nothing consumes, and runs it with targets
// from a pool that frees what a frame no longer uses. Needs an OpenGL 4.5 core context current
// for its whole life.

#include "render/camera.h"
#include "render/environment/environment_lighting.h"
#include "render/frame_plan.h"
#include "render/frame_stats.h"
#include "render/graph/pass_timer.h"
#include "render/graph/target_pool.h"
#include "render/passes/bloom_pass.h"
#include "render/passes/deferred_lighting_pass.h"
#include "render/passes/deform_pass.h"
#include "render/passes/forward_pass.h"
#include "render/passes/light_cull_pass.h"
#include "render/passes/occlusion_pass.h"
#include "render/passes/screen_passes.h"
#include "render/passes/ssr_pass.h"
#include "render/passes/transmission_copy_pass.h"
#include "render/render_target.h"
#include "render/scene/gpu_scene.h"
#include "render/scene/lod_selection.h"
#include "render/shadows/shadow_maps.h"
#include "render/options.h"

#include <functional>
#include <map>
#include <string>
#include <vector>
#include <memory>

namespace cliphud {

// Drawn last, into the output framebuffer (the HUD). Gets the output and its size.
using OverlayDraw = std::function<void(const RenderTarget& output)>;

struct FrameInput {
    const Scene* scene = nullptr;
    GpuScene* gpu = nullptr;
    Camera camera;
    RenderTarget target;
    const Options* options = nullptr;
    double sceneSeconds = 0.0;
    std::size_t trackedObjects = 0; // the overlay pass runs only when there are some
    OverlayDraw overlay;
    // The HUD's depth test (overlay-occlusion, before the overlay pass): one probe per on-screen
    // marker; results gets one byte per probe, 1 where scene geometry hides it. Without
    // probes, or with overlay.occlusion=show, the pass does not run and results is untouched.
    const std::vector<OcclusionProbe>* occlusionProbes = nullptr;
    std::vector<std::uint8_t>* occlusionResults = nullptr;
    // Tests: targets to read back as RGBA floats after the frame, by name ("hdr colour",
    // "ssr reflection", "hdr + reflections", "planar depth"); depth formats come back with the
    // depth in r. A name the frame did not create, or a multisampled target, stays empty.
    std::map<std::string, std::vector<float>>* readback = nullptr;
    // The --env image that env.source=file lights with; null: none loaded.
    std::shared_ptr<const FloatImage> environmentFile;
};

// Height of the horizontal plane that planar reflections mirror about: the largest flat
// reflective surface (the road), 0 when there is none.
float reflectionPlaneHeight(const Scene& scene, float roughnessCutoff);

class Renderer {
public:
    Renderer();
    void render(const FrameInput& input);

    const FrameStats& stats() const { return mStats; }
    const FramePlan& plan() const { return mPlan; }
    // The light-cull pass's clusters of the main view; null when the last frame had none.
    const LightClusters* lightClusters() const {
        return mLightCull ? &mLightCull->main() : nullptr;
    }
    // The prefiltered environment (tests and benchmarks read its textures back).
    const EnvironmentLighting& environment() const { return mEnvironment; }
    // The shadow maps (null before the first frame that casts); tests read them back.
    const ShadowMaps* shadows() const { return mShadows.get(); }

private:
    // The lit frame's single-sample targets, as the passes after the forward pass read them.
    struct Lit {
        ResourceId colour = -1;
        ResourceId depth = -1;
        ResourceId normals = -1;
        ResourceId specularChroma = -1;
    };
    Lit addScene(FrameGraph& graph, const FrameInput& in, const ForwardFrame& ff,
                 const CullResult& cull);
    ResourceId addReflections(FrameGraph& graph, const FrameInput& in, const ForwardFrame& ff,
                              const Lit& lit);
    void addReadback(FrameGraph& graph, const FrameInput& in);
    void recordStats(const FrameGraph& graph, const FrameInput& in, const CullResult& cull,
                     bool timing);

    std::unique_ptr<DeformPass> mDeform; // made on the first frame that plans it
    std::unique_ptr<TransmissionCopyPass> mTransmissionCopy; // likewise
    std::unique_ptr<DeferredLightingPass> mDeferredLighting; // likewise
    std::unique_ptr<BloomPass> mBloom;                       // likewise
    std::unique_ptr<ShadowMaps> mShadows; // likewise; its maps freed when no light casts
    EnvironmentLighting mEnvironment;
    LightBuffer mLights;
    std::vector<GpuLight> mPacked; // this frame's lights, as mLights holds them
    // Made on a frame that plans light-cull, dropped (with its buffers) on one that does not.
    std::unique_ptr<LightCullPass> mLightCull;
    ForwardPass mForward;
    MsaaResolvePass mResolve;
    OcclusionPass mOcclusion;
    SsrPass mSsr;
    TonemapPass mTonemap;
    PresentPass mPresent;
    TargetPool mPool;
    std::unique_ptr<PassTimer> mTimer;
    FramePlan mPlan;
    CullResult mMirroredCull; // forward-planar's draws
    LodSelection mLod;        // this frame's levels of detail, for every view
    FrameStats mStats;
    int mFrame = 0;
    int mMaxSamples = 1;
};

} // namespace cliphud
