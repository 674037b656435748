#pragma once

// projectAndClip for many points per call (10^4 to 10^5 HUD markers per frame and beyond).
//
// Contract: output element i is bit for bit what projectAndClip(world[i], viewProj, viewport,
// options) returns (same per-point arithmetic, vectorised; checked over 10^6 random and
// adversarial points by tests/overlay). Input is packed vec3, output is structure of arrays so
// every store is contiguous; a structure-of-arrays input overload skips the
// de-interleave. The per-call set-up (matrix and viewport checks, constants) is paid
// once; an unusable matrix or viewport fills every element with the invalid result.
// Output arrays must hold count elements and must not overlap the input or each other.

#include "overlay/projection.h"

#include <cstddef>
#include <cstdint>

namespace cliphud {

constexpr std::uint8_t kClipValid = 1u << 0;
constexpr std::uint8_t kClipWasInside = 1u << 1;
constexpr std::uint8_t kClipBehind = 1u << 2;

struct ClipBatchOutput {
    float* screenX;
    float* screenY;
    float* directionX;
    float* directionY;
    float* depth;
    std::uint8_t* flags; // kClipValid | kClipWasInside | kClipBehind
};

// Packed points, the layout callers usually have.
void projectAndClipBatch(const glm::vec3* world, std::size_t count, const glm::mat4& viewProj,
                         const Viewport& viewport, const ClipOptions& options,
                         const ClipBatchOutput& out);

// Structure-of-arrays points: the fastest form (no de-interleaving), same results.
void projectAndClipBatch(const float* x, const float* y, const float* z, std::size_t count,
                         const glm::mat4& viewProj, const Viewport& viewport,
                         const ClipOptions& options, const ClipBatchOutput& out);

// Element i of a filled batch as a ClipResult.
ClipResult clipResultAt(const ClipBatchOutput& out, std::size_t i);

} // namespace cliphud
