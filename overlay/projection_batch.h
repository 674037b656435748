#pragma once

// projectAndClip for many points per call (10^4 to 10^5 HUD markers per frame and beyond).
//
// Contract: output element i is bit for bit what projectAndClip(world[i], viewProj, viewport,
// options) returns: the same float filter and double fallback per point (projection_fast_path.h),
// vectorised, with the few points the filter turns down redone singly. Checked for every
// instruction set over 10^6 random and adversarial points by tests/overlay.
// Input is packed vec3 or structure of arrays (a little faster); output is structure of arrays so
// every store is contiguous. The per-call set-up (matrix and viewport checks, constants) is paid
// once; an unusable matrix or viewport fills every element with the invalid result. Output arrays
// must hold count elements and must not overlap the input or each other.
// Throughput: about 1.2 ns per point with AVX-512 on the machine in the README, so 10^5 markers
// cost 0.12 ms per frame. Keep world coordinates near the camera (camera_relative.h) in large
// worlds: the float filter sends points whose coordinates dwarf their distance to the camera to
// the slow exact path.

#include "overlay/projection.h"

#include <cstddef>
#include <cstdint>

namespace cliphud {

constexpr std::uint8_t kClipValid = 1u << 0;
constexpr std::uint8_t kClipWasInside = 1u << 1;
constexpr std::uint8_t kClipBehind = 1u << 2;

// Which vector instruction set the batch loop runs with. Automatic picks the widest this CPU
// supports (checked once at run time, so the default build stays baseline x86-64); a narrower
// choice is for benchmarks and tests, and is capped at what the CPU supports. All give identical
// results.
enum class BatchIsa { Baseline, Avx2, Avx512, Automatic };

// The instruction set a call with `wanted` actually uses.
BatchIsa batchIsa(BatchIsa wanted = BatchIsa::Automatic);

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
                         const ClipBatchOutput& out, BatchIsa isa = BatchIsa::Automatic);

// Structure-of-arrays points: the fastest form (no de-interleaving), same results.
void projectAndClipBatch(const float* x, const float* y, const float* z, std::size_t count,
                         const glm::mat4& viewProj, const Viewport& viewport,
                         const ClipOptions& options, const ClipBatchOutput& out,
                         BatchIsa isa = BatchIsa::Automatic);

// Element i of a filled batch as a ClipResult.
ClipResult clipResultAt(const ClipBatchOutput& out, std::size_t i);

} // namespace cliphud
