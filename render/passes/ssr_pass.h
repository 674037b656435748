#pragma once
// Screen-space reflections as frame-graph passes, chosen by ssr.method:
//   linear | refine | dda   ssr-trace (compute) -> ssr-composite
//   hiz                     hiz-build -> ssr-trace -> ssr-composite
//   ssr.resolution=half     ... ssr-trace (half size, hit positions) -> ssr-resolve (full size:
//                           each pixel's own hit from its neighbours') -> ssr-composite
//   planar                  forward-planar (the scene mirrored about the road plane, clipped
//                           below it) -> ssr-composite: the exact reference, at the cost of a
//                           second scene render
// ssr.debug=difference also runs forward-planar beside the trace, to show |result - reference|.
// ssr.source=previous marches last frame's colour and depth (the seed's way) and keeps their
// copies as history targets that exist only while that source is chosen; ssr-history refreshes
// them at the end of the frame.

#include "render/camera.h"
#include "render/gl/program.h"
#include "render/gl/texture.h"
#include "render/graph/frame_graph.h"
#include "render/passes/forward_pass.h"
#include "render/passes/hiz_pyramid.h"
#include "render/settings.h"

#include <map>
#include <string>

namespace cliphud {

enum class SsrMethod { Linear, Refine, Dda, HiZ, Planar };
SsrMethod ssrMethodFromSettings(const Settings& settings);

struct SsrFrame {
    ResourceId colour = -1; // single-sample HDR, lit
    ResourceId depth = -1;  // single-sample window depth
    ResourceId normalRoughness = -1;
    Camera camera;
    float aspect = 1.0f;
    int width = 0;
    int height = 0;
    int frameIndex = 0;
    float planeHeight = 0.0f; // the road plane for the planar reference
    ForwardFrame forward;     // for the planar pass
    const CullResult* mirroredCull = nullptr;
};

class SsrPass {
public:
    SsrPass();
    // Returns the HDR colour with reflections (or the debug view).
    ResourceId add(FrameGraph& graph, const SsrFrame& frame, const Settings& settings,
                   ForwardPass& forward, const std::string& reason);
    // Drops the history copies (when the source is no longer `previous`).
    void releaseHistory();
    std::size_t historyBytes() const {
        return mHistoryColour.byteSize() + mHistoryDepth.byteSize();
    }

private:
    // hits: the half-resolution trace, which writes hit positions for ssr-resolve.
    const gl::Program& traceProgram(SsrMethod method, bool steps, bool fragment, bool hits);
    const gl::Program& program(const std::string& defines, bool fragment);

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
