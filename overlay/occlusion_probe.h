#pragma once
// One on-screen marker's depth test, as the HUD asks it and the renderer's overlay-occlusion
// pass answers it from the frame's depth buffer: is there scene geometry nearer than the
// marker's point (less its tolerance) at that pixel? Plain data, laid out as the shader's std430
// Probe (shaders/marker_occlusion.comp).

#include <glm/vec2.hpp>

namespace cliphud {

struct OcclusionProbe {
    glm::vec2 pixel{0.0f};  // HUD pixels, origin top-left of the output
    float depth = 1.0f;     // window depth of the marker's point, [0, 1]
    float tolerance = 0.0f; // metres nearer than the point before it counts as hidden
};
static_assert(sizeof(OcclusionProbe) == 16, "must match the shader's std430 layout");

} // namespace cliphud
