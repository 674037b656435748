#include "overlay/box_bounds.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace cliphud {

namespace {

bool finite(const glm::dvec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// A convex face clipped by 5 planes has at most 4 + 5 vertices. A degenerate one (the side
// faces of a flat box are segments) can, by rounding, cross a plane more than twice; the cap
// then drops the extra vertices rather than overrun (a point lost there is within rounding of
// the ones kept).
constexpr int kMaxPolygon = 16;

struct Polygon {
    glm::dvec4 v[kMaxPolygon];
    int n = 0;
};

// Sutherland-Hodgman against one plane (inside: dot >= 0), in homogeneous clip space, where
// clipping is linear and so exact up to the rounding of the intersection parameter.
void clipAgainst(const Polygon& in, const glm::dvec4& plane, Polygon& out) {
    out.n = 0;
    if (in.n == 0) {
        return;
    }
    glm::dvec4 a = in.v[in.n - 1];
    double da = glm::dot(plane, a);
    for (int k = 0; k < in.n; ++k) {
        const glm::dvec4& b = in.v[k];
        const double db = glm::dot(plane, b);
        if ((da >= 0.0) != (db >= 0.0) && out.n < kMaxPolygon) {
            out.v[out.n++] = a + (b - a) * (da / (da - db));
        }
        if (db >= 0.0 && out.n < kMaxPolygon) {
            out.v[out.n++] = b;
        }
        a = b;
        da = db;
    }
}

struct NdcBox {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    int points = 0;
    void add(const glm::dvec4& p) {
        // Every clipped point has w >= |x|, |y| (the side planes), so w > 0 but for the one
        // point x = y = w = 0, which has no image.
        if (!(p.w > 0.0)) {
            return;
        }
        const double x = p.x / p.w, y = p.y / p.w;
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
        ++points;
    }
};

} // namespace

BoxProjector::BoxProjector(const glm::mat4& viewProj, const Viewport& viewport,
                           DepthConvention depth)
    : mMatrix(viewProj), mVx(viewport.x), mVy(viewport.y), mWidth(viewport.width),
      mHeight(viewport.height) {
    glm::dvec4 nearPlane(0.0, 0.0, 1.0, 1.0); // OpenGL: z >= -w
    if (depth == DepthConvention::ZeroToOne) {
        nearPlane = {0.0, 0.0, 1.0, 0.0}; // z >= 0
    } else if (depth == DepthConvention::ReversedZeroToOne) {
        nearPlane = {0.0, 0.0, -1.0, 1.0}; // z <= w
    }
    mClipPlanes[0] = {1.0, 0.0, 0.0, 1.0};  // left: x >= -w
    mClipPlanes[1] = {-1.0, 0.0, 0.0, 1.0}; // right: x <= w
    mClipPlanes[2] = {0.0, 1.0, 0.0, 1.0};  // bottom: y >= -w
    mClipPlanes[3] = {0.0, -1.0, 0.0, 1.0}; // top: y <= w
    mClipPlanes[4] = nearPlane;
    bool usable = std::isfinite(mVx) && std::isfinite(mVy) && std::isfinite(mWidth) &&
                  std::isfinite(mHeight) && mWidth > 0.0 && mHeight > 0.0;
    for (int c = 0; c < 4; ++c) {
        usable = usable && finite(mMatrix[c]);
    }
    const glm::dmat4 transposed = glm::transpose(mMatrix);
    for (int j = 0; j < kPlanes; ++j) {
        // dot(P, M v) = dot(M^T P, v): the plane over world points.
        glm::dvec4 world = transposed * mClipPlanes[j];
        const double length = glm::length(glm::dvec3(world));
        // A plane with no direction in world (a degenerate matrix) never rejects a sphere; the
        // exact clip-space test below still decides.
        world = length > 0.0 ? world / length : glm::dvec4(0.0, 0.0, 0.0, 1.0);
        mWorldPlanes[j] = world;
        mWorldPlanesFloat[j] = glm::vec4(world);
    }
    mUsable = usable;
}

bool BoxProjector::bound(const glm::vec3& centre, const glm::quat& orientation,
                         const glm::vec3& halfExtent, BoxBounds& out) const {
    out = BoxBounds{};
    const glm::dvec3 e = glm::max(glm::dvec3(halfExtent), glm::dvec3(0.0));
    const glm::dvec3 p(centre);
    if (!mUsable || !(e.x > 0.0 || e.y > 0.0 || e.z > 0.0) || !std::isfinite(e.x + e.y + e.z) ||
        !std::isfinite(p.x + p.y + p.z)) {
        return false;
    }
    // Sphere test first (it needs no orientation): most boxes out of view are far outside some
    // plane, and the HUD asks this of every box whose centre is out of view.
    const double radius = glm::length(e);
    const double scale = std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z);
    for (const glm::dvec4& plane : mWorldPlanes) {
        const double distance = glm::dot(glm::dvec3(plane), p) + plane.w;
        // The slack covers the rounding of the distance (a few ulps of its terms).
        if (distance + radius + 1e-12 * (scale + std::fabs(plane.w) + radius) < 0.0) {
            return false;
        }
    }

    glm::dquat q(orientation);
    const double norm2 = glm::dot(q, q);
    if (!(norm2 > 0.0) || !std::isfinite(norm2)) {
        return false;
    }
    const glm::dmat3 rotation = glm::mat3_cast(q / std::sqrt(norm2));
    const glm::dvec4 c = mMatrix * glm::dvec4(p, 1.0);
    const glm::dvec4 axis[3] = {mMatrix * glm::dvec4(rotation[0] * e.x, 0.0),
                                mMatrix * glm::dvec4(rotation[1] * e.y, 0.0),
                                mMatrix * glm::dvec4(rotation[2] * e.z, 0.0)};

    // Exact in clip space: the box is wholly outside a plane when its centre's distance is
    // beyond the sum of its axes' |distances|, wholly inside when within it.
    unsigned straddled = 0;
    for (int j = 0; j < kPlanes; ++j) {
        const glm::dvec4& plane = mClipPlanes[j];
        const double s = glm::dot(plane, c);
        const double r = std::fabs(glm::dot(plane, axis[0])) + std::fabs(glm::dot(plane, axis[1])) +
                         std::fabs(glm::dot(plane, axis[2]));
        if (!(s + r >= 0.0)) { // also NaN
            return false;
        }
        if (s - r < 0.0) {
            straddled |= 1u << j;
        }
    }

    NdcBox ndc;
    if (straddled == 0) {
        for (int k = 0; k < 8; ++k) {
            ndc.add(c + ((k & 1) ? axis[0] : -axis[0]) + ((k & 2) ? axis[1] : -axis[1]) +
                    ((k & 4) ? axis[2] : -axis[2]));
        }
    } else {
        // The projection of the clipped solid is that of its clipped faces: a ray through a
        // pixel that meets the solid leaves the box through a face, at a point in the view
        // volume (the ray stays inside the side planes and beyond the near plane).
        Polygon buffers[2];
        for (int k = 0; k < 3; ++k) {
            const glm::dvec4& u = axis[(k + 1) % 3];
            const glm::dvec4& v = axis[(k + 2) % 3];
            for (int side = -1; side <= 1; side += 2) {
                const glm::dvec4 f = c + double(side) * axis[k];
                Polygon* in = &buffers[0];
                Polygon* next = &buffers[1];
                in->n = 4;
                in->v[0] = f + u + v;
                in->v[1] = f - u + v;
                in->v[2] = f - u - v;
                in->v[3] = f + u - v;
                for (int j = 0; j < kPlanes && in->n > 0; ++j) {
                    if (straddled & (1u << j)) {
                        clipAgainst(*in, mClipPlanes[j], *next);
                        std::swap(in, next);
                    }
                }
                for (int i = 0; i < in->n; ++i) {
                    ndc.add(in->v[i]);
                }
            }
        }
        out.clipped = true;
    }
    if (ndc.points == 0 || !std::isfinite(ndc.x0 + ndc.x1 + ndc.y0 + ndc.y1)) {
        return false;
    }
    const auto px = [this](double x) {
        return float(std::clamp(mVx + (x + 1.0) * 0.5 * mWidth, mVx, mVx + mWidth));
    };
    const auto py = [this](double y) {
        return float(std::clamp(mVy + (1.0 - y) * 0.5 * mHeight, mVy, mVy + mHeight));
    };
    out.min = {px(ndc.x0), py(ndc.y1)};
    out.max = {px(ndc.x1), py(ndc.y0)};
    return true;
}

bool orientedBoxBounds(const glm::vec3& centre, const glm::quat& orientation,
                       const glm::vec3& halfExtent, const glm::mat4& viewProj,
                       const Viewport& viewport, DepthConvention depth, BoxBounds& out) {
    return BoxProjector(viewProj, viewport, depth).bound(centre, orientation, halfExtent, out);
}

} // namespace cliphud
