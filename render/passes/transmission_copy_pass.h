#pragma once
// transmission-copy: the opaque scene's HDR colour (the forward pass's target, multisampled or
// not) copied into a single-sample RGBA16F texture with a full mip chain, in compute, for the
// transmissive draws to refract (transmission.glsl). Exists only in a frame whose plan runs
// it: a visible transmissive material.

#include "render/gl/program.h"
#include "render/graph/frame_graph.h"

namespace cliphud {

class TransmissionCopyPass {
public:
    // Levels of the copy of a width x height colour: down to 1x1, as the mip rule counts them.
    static int levelCount(int width, int height);
    // Adds the pass reading `colour`; returns the copy ("scene colour"), left trilinear-filtered
    // and clamped to its edge.
    ResourceId add(FrameGraph& graph, ResourceId colour, const std::string& reason);

private:
    gl::Program mSingle = gl::Program::compute("transmission_copy.comp");
    gl::Program mMultisampled =
        gl::Program::compute("transmission_copy.comp", "#define MULTISAMPLED 1\n");
};

} // namespace cliphud
