#pragma once
// The HUD's depth test: for each on-screen marker, whether scene geometry hides it, read from
// this frame's depth buffer by a compute pass (shaders/marker_occlusion.comp) and read back at
// once, so the layout drawn this frame uses this frame's answer. Costs one small dispatch and a
// read of 4 bytes per probe (a GPU stall; the overlay pass follows it anyway).

#include "render/gl/handle.h"
#include "render/gl/program.h"
#include "render/graph/frame_graph.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cliphud {

// Laid out as the shader's std430 Probe.
struct OcclusionProbe {
    glm::vec2 pixel{0.0f};  // HUD pixels, origin top-left of the output
    float depth = 1.0f;     // window depth of the marker's point, [0, 1]
    float tolerance = 0.0f; // metres nearer than the point before it counts as hidden
};
static_assert(sizeof(OcclusionProbe) == 16, "must match the shader's std430 layout");

class OcclusionPass {
public:
    OcclusionPass();
    // results gets one byte per probe (1: occluded) when the pass has run.
    void add(FrameGraph& graph, ResourceId depth, const glm::mat4& projection,
             const std::vector<OcclusionProbe>& probes, std::vector<std::uint8_t>& results,
             const std::string& reason);

private:
    void ensureCapacity(std::size_t probes);

    gl::Program mProgram;
    gl::BufferHandle mProbes;
    gl::BufferHandle mResults;
    std::size_t mCapacity = 0;
};

} // namespace cliphud
