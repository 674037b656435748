#include "overlay/projection.h"

#include "overlay/projection_kernel.h"

namespace cliphud {

SafeRect safeRectangle(const Viewport& viewport, const Insets& insets) {
    const auto g =
        detail::safeGeometry(viewport.x, viewport.y, viewport.width, viewport.height, insets);
    return {g.left, g.top, g.right, g.bottom};
}

ClipResult projectAndClip(const glm::vec3& world, const glm::mat4& viewProj,
                          const Viewport& viewport, const ClipOptions& options) {
    const glm::dmat4 m(viewProj);
    const auto k = detail::prepareKernel<float>(m, detail::allFinite(m), viewport, options);
    if (!k.usable) {
        return detail::invalidResult(k);
    }
    double cx, cy, cz, cw;
    detail::transformPoint(world.x, world.y, world.z, k.m, cx, cy, cz, cw);
    float sx, sy, dx, dy, depth;
    std::uint8_t flags;
    detail::clipPoint(cx, cy, cz, cw, k, sx, sy, dx, dy, depth, flags);
    return detail::toResult(sx, sy, dx, dy, depth, flags);
}

glm::vec2 placeOnSafeBorder(const glm::vec2& direction, const Viewport& viewport,
                            const Insets& insets) {
    ClipOptions options;
    options.safeArea = insets;
    const auto k = detail::prepareKernel<float>(glm::dmat4(1.0), true, viewport, options);
    const double dxWide = direction.x;
    const double dyWide = direction.y;
    const double dMax = detail::maxOf(std::fabs(dxWide), std::fabs(dyWide));
    if (!k.usable || !std::isfinite(dMax)) {
        return {k.centreX, k.centreY};
    }
    const double scale = detail::inversePowerOfTwo(dMax);
    const bool none = dMax == 0.0;
    const float dx = none ? 0.0f : float(dxWide * scale);
    const float dy = none ? 1.0f : float(dyWide * scale);
    const auto p = detail::borderPoint(dx, dy, k);
    return {p.x, p.y};
}

} // namespace cliphud
