#include "overlay/projection_batch.h"

#include "overlay/projection_kernel.h"

#include <algorithm>

namespace cliphud {

static_assert(kClipValid == detail::kFlagValid && kClipWasInside == detail::kFlagWasInside &&
                  kClipBehind == detail::kFlagBehind,
              "public and kernel flag bits must match");
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "packed vec3 expected");

namespace {

void fillInvalid(const detail::KernelConstants<float>& k, std::size_t count,
                 const ClipBatchOutput& out) {
    const ClipResult invalid = detail::invalidResult(k);
    std::fill_n(out.screenX, count, invalid.screen.x);
    std::fill_n(out.screenY, count, invalid.screen.y);
    std::fill_n(out.directionX, count, invalid.direction.x);
    std::fill_n(out.directionY, count, invalid.direction.y);
    std::fill_n(out.depth, count, invalid.depth);
    std::fill_n(out.flags, count, std::uint8_t{0});
}

// The vectorised loop: structure of arrays in and out, no aliasing.
void clipRange(const float* __restrict x, const float* __restrict y, const float* __restrict z,
               std::size_t count, const detail::KernelConstants<float>& k,
               float* __restrict screenX, float* __restrict screenY, float* __restrict directionX,
               float* __restrict directionY, float* __restrict depth,
               std::uint8_t* __restrict flags) {
    // A local copy: loads from it cannot trap, so GCC if-converts the short-circuit tests.
    const detail::KernelConstants<float> kl = k;
#pragma omp simd
    for (std::size_t i = 0; i < count; ++i) {
        double cx, cy, cz, cw;
        detail::transformPoint(x[i], y[i], z[i], kl.m, cx, cy, cz, cw);
        float sx, sy, dx, dy, d;
        std::uint8_t f;
        detail::clipPoint(cx, cy, cz, cw, kl, sx, sy, dx, dy, d, f);
        screenX[i] = sx;
        screenY[i] = sy;
        directionX[i] = dx;
        directionY[i] = dy;
        depth[i] = d;
        flags[i] = f;
    }
}

} // namespace

void projectAndClipBatch(const float* x, const float* y, const float* z, std::size_t count,
                         const glm::mat4& viewProj, const Viewport& viewport,
                         const ClipOptions& options, const ClipBatchOutput& out) {
    const glm::dmat4 m(viewProj);
    const auto k = detail::prepareKernel<float>(m, detail::allFinite(m), viewport, options);
    if (!k.usable) {
        fillInvalid(k, count, out);
        return;
    }
    clipRange(x, y, z, count, k, out.screenX, out.screenY, out.directionX, out.directionY,
              out.depth, out.flags);
}

void projectAndClipBatch(const glm::vec3* world, std::size_t count, const glm::mat4& viewProj,
                         const Viewport& viewport, const ClipOptions& options,
                         const ClipBatchOutput& out) {
    const glm::dmat4 m(viewProj);
    const auto k = detail::prepareKernel<float>(m, detail::allFinite(m), viewport, options);
    if (!k.usable) {
        fillInvalid(k, count, out);
        return;
    }
    // Baseline x86-64 (SSE2) cannot vectorise a stride-3 load, so split small blocks into
    // structure of arrays on the stack first; they stay in L1.
    constexpr std::size_t kBlock = 256;
    alignas(64) float bx[kBlock];
    alignas(64) float by[kBlock];
    alignas(64) float bz[kBlock];
    for (std::size_t base = 0; base < count; base += kBlock) {
        const std::size_t n = std::min(kBlock, count - base);
        const glm::vec3* p = world + base;
        for (std::size_t i = 0; i < n; ++i) {
            bx[i] = p[i].x;
            by[i] = p[i].y;
            bz[i] = p[i].z;
        }
        clipRange(bx, by, bz, n, k, out.screenX + base, out.screenY + base, out.directionX + base,
                  out.directionY + base, out.depth + base, out.flags + base);
    }
}

ClipResult clipResultAt(const ClipBatchOutput& out, std::size_t i) {
    return detail::toResult(out.screenX[i], out.screenY[i], out.directionX[i], out.directionY[i],
                            out.depth[i], out.flags[i]);
}

} // namespace cliphud
