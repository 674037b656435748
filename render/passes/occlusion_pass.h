#pragma once
// The HUD's depth test: for each on-screen marker, whether scene geometry hides it, read from
// this frame's depth buffer by a compute pass (shaders/marker_occlusion.comp) and read back at
// once, so the layout drawn this frame uses this frame's answer. Costs one small dispatch and a
// read of 4 bytes per probe (a GPU stall; the overlay pass follows it anyway).

#include "overlay/occlusion_probe.h"
#include "render/gl/handle.h"
#include "render/gl/program.h"
#include "render/graph/frame_graph.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cliphud {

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
