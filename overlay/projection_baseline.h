#pragma once

// The per-axis clamp ProjectAndClipToViewport, the usual way to pin an off-screen point to the
// viewport edge, reproduced faithfully as the baseline that tests and benchmarks compare
// against. Do not fix it.
//
// What it does: c = worldViewProjection * (world, 1); clamps x to [-w, w], then y to [-w, w],
// then z to [0, w] (Direct3D depth), one comparison at a time in that order; wasInside is false
// if any clamp fired; divides x, y, z by w; maps to the viewport with y down.
// Known failures, each pinned down by tests/overlay/hard_cases_test.cpp: for w < 0 every clamp
// range is inverted and the point always lands on the top-right corner; w = 0 divides by zero
// (NaN); per-axis clamping moves the point off the line from the centre; OpenGL points with
// z < 0 (the nearer half of the depth range) are reported outside; float precision is lost when
// a large translation is composed into the matrix.

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "overlay/projection.h"

namespace cliphud {

struct BaselineResult {
    glm::vec2 screen; // the baseline's return value
    float depth;      // computed by the baseline but not returned by it
    bool wasInside;   // the baseline's pWasInsideScreen
};

BaselineResult projectAndClipBaseline(const glm::vec3& world, const glm::mat4& worldViewProjection,
                                      const Viewport& viewport, float minZ = 0.0f,
                                      float maxZ = 1.0f);

} // namespace cliphud
