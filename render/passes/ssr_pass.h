#pragma once
// Screen-space reflections as frame-graph passes, one function each; the frame plan decides
// which run (frame_plan.h) and the renderer calls them in this order:
//   hiz-build       ssr.method=hiz: the closest-depth pyramid the trace descends
//   ssr-trace       one ray per pixel (full) or per 2x2 pixels (half: hit positions)
//   ssr-resolve     half resolution: each full-resolution pixel's own hit from its neighbours'
//                   (a target of its own only for a debug view)
//   ssr-composite   adds reflections (or the planar render, or a debug view) to the colour;
//                   without a debug view it resolves the half-resolution hits itself, one
//                   full-resolution pass instead of two
//   ssr-history     ssr.source=previous: keeps this frame's colour and depth for the next
// The planar reference (forward-planar) is the forward pass mirrored about the road plane.
// Texture and image units and the METHOD define values come from shaders/ssr_interface.h, which
// the GLSL includes too.

#include "render/camera.h"
#include "render/environment/environment_lighting.h"
#include "render/gl/program.h"
#include "render/gl/texture.h"
#include "render/graph/frame_graph.h"
#include "render/options.h"
#include "render/passes/hiz_pyramid.h"
#include "render/scene/scene.h"

#include <map>
#include <string>

namespace cliphud {

// What every SSR pass of one frame reads: the options, the view and the lit frame's targets.
struct SsrFrame {
    SsrOptions options;
    ResourceId colour = -1; // single-sample HDR, lit
    ResourceId depth = -1;  // single-sample window depth
    ResourceId normalRoughness = -1;
    ResourceId specularChroma = -1; // the composite's weight colour (forward_pass.h)
    Camera camera;
    float aspect = 1.0f;
    int width = 0;
    int height = 0;
    int frameIndex = 0;
    float planeHeight = 0.0f; // the road plane of the planar reference
    const Scene* scene = nullptr;
    // What misses show: the forward pass's prefiltered environment at the pixel's roughness.
    const EnvironmentLighting* environment = nullptr;
    EnvironmentOptions env;
    bool resolveInComposite = false; // the frame plan's: ssr-composite resolves the hits itself
};

// The targets the SSR passes hand on to each other; -1 where a pass did not run.
struct SsrTargets {
    ResourceId planar = -1;     // forward-planar colour
    ResourceId hiz = -1;        // hiz-build
    ResourceId traced = -1;     // ssr-trace: reflections (full) or hit positions (half)
    ResourceId reflection = -1; // full-resolution reflections: traced, or ssr-resolve's
    ResourceId steps = -1;      // ssr.debug=steps: steps per pixel
    ResourceId result = -1;     // ssr-composite: the colour with reflections
};

class SsrPass {
public:
    SsrPass();
    // Before the passes: keeps, makes or drops the previous-frame copies for this frame.
    void beginFrame(const SsrFrame& frame);

    void addHiZBuild(FrameGraph& graph, const SsrFrame& frame, SsrTargets& t,
                     const std::string& reason);
    void addTrace(FrameGraph& graph, const SsrFrame& frame, SsrTargets& t,
                  const std::string& reason);
    void addResolve(FrameGraph& graph, const SsrFrame& frame, SsrTargets& t,
                    const std::string& reason);
    void addComposite(FrameGraph& graph, const SsrFrame& frame, SsrTargets& t,
                      const std::string& reason);
    void addHistory(FrameGraph& graph, const SsrFrame& frame, const SsrTargets& t,
                    const std::string& reason);

    // Drops the previous-frame copies (when no frame marches them).
    void releaseHistory();
    std::size_t historyBytes() const {
        return mHistoryColour.byteSize() + mHistoryDepth.byteSize();
    }

private:
    // The march's program for these options: METHOD, HITS (half resolution), DEBUG_STEPS, the
    // stage; resolve: the ssr-resolve variant, composite: the one that composites in place.
    const gl::Program& traceProgram(const SsrOptions& options, bool fragment, bool resolve,
                                    bool composite = false);
    bool useHistory(const SsrFrame& frame) const {
        return frame.options.source == SsrSource::Previous && mHistoryValid;
    }

    std::map<std::string, gl::Program> mPrograms; // ssr_trace.glsl variants, by their defines
    gl::VertexArrayHandle mEmptyVao;
    HiZPyramid mHiZ;
    gl::Program mComposite;
    gl::Program mCopyDepth;
    gl::Texture mHistoryColour;
    gl::Texture mHistoryDepth;
    glm::mat4 mHistoryViewProj{1.0f};
    bool mHistoryValid = false;
};

} // namespace cliphud
