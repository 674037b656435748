#pragma once
// deferred-lighting: with render.shading=deferred, the scene's punctual lights (the clusters'
// or all of them, their shadows included) on the pixels the forward pass left them to, in one
// compute dispatch over the surface data it wrote (deferred_lighting.comp), added to the HDR
// colour in place. Runs between the forward pass and what reads its colour.

#include "render/gl/program.h"
#include "render/graph/frame_graph.h"
#include "render/passes/forward_pass.h"

namespace cliphud {

class DeferredLightingPass {
public:
    // `frame`: the forward pass's (its lights, shadows, clusters and camera); `targets`: its
    // outputs, with the surface data (frame.deferDirect on).
    void add(FrameGraph& graph, const ForwardFrame& frame, const ForwardOutputs& targets,
             const std::string& reason);

private:
    gl::Program mProgram = gl::Program::compute("deferred_lighting.comp");
};

} // namespace cliphud
