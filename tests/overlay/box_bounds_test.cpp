// BoxProjector (overlay/box_bounds.h): the screen rectangle of an oriented box's visible part,
// clipped against the near and side planes. Each hard case is named and checked against an
// independent exact reference: the box and the view volume as 11 half-spaces in world space,
// every vertex of their intersection found by solving each triple of planes in long double,
// projected, min and max taken (a linear-fractional function such as x/w has its extremes over
// a bounded convex polytope at its vertices). The reference itself is checked against a dense
// sampling of the box surface.
//
// Tolerance: kBoundTolerance = 1e-3 px. The result is rounded to float pixels (half an ulp of
// 1280 px is 6e-5 px); the double clipping from float inputs errs by about 1e-16 of the clip
// coordinates, which is below 1e-7 px even for the 1e5 m cases; the long-double reference is
// closer still. So 1e-3 px is some 15 float ulps, while any real mistake (a corner behind the
// eye projected, a clip vertex missed, a wrong near plane) moves a bound by whole pixels.

#include "overlay/box_bounds.h"
#include "overlay/projection.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace cliphud::test {
namespace {

constexpr float kBoundTolerance = 1e-3f;
constexpr Viewport kView{0.0f, 0.0f, 1280.0f, 720.0f};
const glm::vec3 kEye(0.0f, 1.2f, 0.0f);
const glm::quat kIdentity(1.0f, 0.0f, 0.0f, 0.0f);

// Driver's eye at kEye looking down -z, 60 degree vertical field of view, 16:9.
glm::mat4 driverCamera(float near = 0.1f, float far = 1000.0f) {
    return glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, near, far) *
           glm::lookAt(kEye, kEye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
}

glm::quat yawDegrees(float degrees) {
    return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0));
}

// ---- the reference ---------------------------------------------------------------------------

using LD = long double;

struct Plane { // n . x + d >= 0
    LD n[3];
    LD d;
};

struct Reference {
    bool visible = false;
    LD x0 = 0, y0 = 0, x1 = 0, y1 = 0; // px
    int vertices = 0;
};

struct LMatrix {
    LD m[4][4]; // m[column][row], as glm
    explicit LMatrix(const glm::mat4& g) {
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                m[c][r] = LD(g[c][r]);
            }
        }
    }
    LD row(int r, const LD x[3]) const {
        return m[0][r] * x[0] + m[1][r] * x[1] + m[2][r] * x[2] + m[3][r];
    }
};

// The box's axes in world: the columns of the rotation of q (normalised), written out.
void boxAxes(glm::quat q, LD u[3][3]) {
    LD w = q.w, x = q.x, y = q.y, z = q.z;
    const LD n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    const LD r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)},
                        {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)},
                        {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)}};
    for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) {
            u[k][i] = r[k][i];
        }
    }
}

std::vector<Plane> constraints(glm::vec3 centre, glm::quat q, glm::vec3 half, const glm::mat4& vp,
                               DepthConvention depth) {
    std::vector<Plane> planes;
    LD u[3][3];
    boxAxes(q, u);
    const LD p[3] = {centre.x, centre.y, centre.z};
    const LD e[3] = {std::max(half.x, 0.0f), std::max(half.y, 0.0f), std::max(half.z, 0.0f)};
    for (int k = 0; k < 3; ++k) {
        const LD up = u[k][0] * p[0] + u[k][1] * p[1] + u[k][2] * p[2];
        planes.push_back({{u[k][0], u[k][1], u[k][2]}, e[k] - up});    // u.(x - p) >= -e
        planes.push_back({{-u[k][0], -u[k][1], -u[k][2]}, e[k] + up}); // u.(x - p) <= e
    }
    // Clip planes over (x, y, z, w) pulled back to world by the matrix.
    LD nearPlane[4] = {0, 0, 1, 1};
    if (depth == DepthConvention::ZeroToOne) {
        nearPlane[3] = 0;
    } else if (depth == DepthConvention::ReversedZeroToOne) {
        nearPlane[2] = -1;
    }
    const LD clipPlanes[5][4] = {{1, 0, 0, 1},
                                 {-1, 0, 0, 1},
                                 {0, 1, 0, 1},
                                 {0, -1, 0, 1},
                                 {nearPlane[0], nearPlane[1], nearPlane[2], nearPlane[3]}};
    const LMatrix m(vp);
    for (const auto& c : clipPlanes) {
        Plane w{};
        for (int col = 0; col < 4; ++col) {
            LD s = 0;
            for (int r = 0; r < 4; ++r) {
                s += c[r] * m.m[col][r];
            }
            (col < 3 ? w.n[col] : w.d) = s;
        }
        planes.push_back(w);
    }
    return planes;
}

LD normOf(const Plane& p) {
    return std::sqrt(p.n[0] * p.n[0] + p.n[1] * p.n[1] + p.n[2] * p.n[2]);
}

Reference reference(glm::vec3 centre, glm::quat q, glm::vec3 half, const glm::mat4& vp,
                    Viewport view = kView,
                    DepthConvention depth = DepthConvention::NegativeOneToOne) {
    const std::vector<Plane> planes = constraints(centre, q, half, vp, depth);
    const LMatrix m(vp);
    Reference out;
    LD x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    const std::size_t n = planes.size();
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = a + 1; b < n; ++b) {
            for (std::size_t c = b + 1; c < n; ++c) {
                const Plane& A = planes[a];
                const Plane& B = planes[b];
                const Plane& C = planes[c];
                // Cramer's rule for n . x = -d.
                const auto det3 = [](const LD r0[3], const LD r1[3], const LD r2[3]) {
                    return r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) -
                           r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) +
                           r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
                };
                const LD det = det3(A.n, B.n, C.n);
                if (!(std::fabs(det) > 1e-12L * normOf(A) * normOf(B) * normOf(C))) {
                    continue;
                }
                const LD rhs[3] = {-A.d, -B.d, -C.d};
                LD x[3];
                for (int k = 0; k < 3; ++k) {
                    LD r0[3] = {A.n[0], A.n[1], A.n[2]};
                    LD r1[3] = {B.n[0], B.n[1], B.n[2]};
                    LD r2[3] = {C.n[0], C.n[1], C.n[2]};
                    r0[k] = rhs[0], r1[k] = rhs[1], r2[k] = rhs[2];
                    x[k] = det3(r0, r1, r2) / det;
                }
                const LD size = std::fabs(x[0]) + std::fabs(x[1]) + std::fabs(x[2]) + 1;
                bool feasible = true;
                for (const Plane& p : planes) {
                    const LD v = p.n[0] * x[0] + p.n[1] * x[1] + p.n[2] * x[2] + p.d;
                    feasible = feasible && v >= -1e-12L * (normOf(p) * size + std::fabs(p.d));
                }
                const LD w = m.row(3, x);
                if (!feasible || !(w > 0)) {
                    continue;
                }
                const LD sx = view.x + (m.row(0, x) / w + 1) * 0.5L * view.width;
                const LD sy = view.y + (1 - m.row(1, x) / w) * 0.5L * view.height;
                x0 = std::min(x0, sx), x1 = std::max(x1, sx);
                y0 = std::min(y0, sy), y1 = std::max(y1, sy);
                ++out.vertices;
            }
        }
    }
    if (out.vertices > 0) {
        out.visible = true;
        out.x0 = x0, out.y0 = y0, out.x1 = x1, out.y1 = y1;
    }
    return out;
}

// The bound of box-surface points in the view volume, on an n x n grid per face.
Reference sampled(glm::vec3 centre, glm::quat q, glm::vec3 half, const glm::mat4& vp, int n) {
    LD u[3][3];
    boxAxes(q, u);
    const LMatrix m(vp);
    const LD e[3] = {half.x, half.y, half.z};
    Reference out;
    LD x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        for (int side = -1; side <= 1; side += 2) {
            for (int a = 0; a <= n; ++a) {
                for (int b = 0; b <= n; ++b) {
                    const LD s = -1 + 2 * LD(a) / n, t = -1 + 2 * LD(b) / n;
                    LD x[3];
                    for (int c = 0; c < 3; ++c) {
                        x[c] = LD(centre[c]) + side * e[k] * u[k][c] + s * e[i] * u[i][c] +
                               t * e[j] * u[j][c];
                    }
                    const LD cx = m.row(0, x), cy = m.row(1, x), cz = m.row(2, x), cw = m.row(3, x);
                    if (!(cw >= std::fabs(cx) && cw >= std::fabs(cy) && cz + cw >= 0 && cw > 0)) {
                        continue;
                    }
                    const LD sx = (cx / cw + 1) * 0.5L * kView.width;
                    const LD sy = (1 - cy / cw) * 0.5L * kView.height;
                    x0 = std::min(x0, sx), x1 = std::max(x1, sx);
                    y0 = std::min(y0, sy), y1 = std::max(y1, sy);
                    ++out.vertices;
                }
            }
        }
    }
    if (out.vertices > 0) {
        out.visible = true;
        out.x0 = x0, out.y0 = y0, out.x1 = x1, out.y1 = y1;
    }
    return out;
}

// ---- helpers -----------------------------------------------------------------------------------

BoxBounds boundOf(glm::vec3 centre, glm::quat q, glm::vec3 half, const glm::mat4& vp,
                  bool expectVisible = true, Viewport view = kView,
                  DepthConvention depth = DepthConvention::NegativeOneToOne) {
    BoxBounds b;
    const bool visible = orientedBoxBounds(centre, q, half, vp, view, depth, b);
    EXPECT_EQ(visible, expectVisible);
    EXPECT_TRUE(std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.max.x) &&
                std::isfinite(b.max.y));
    return b;
}

void expectMatchesReference(glm::vec3 centre, glm::quat q, glm::vec3 half, const glm::mat4& vp,
                            Viewport view = kView,
                            DepthConvention depth = DepthConvention::NegativeOneToOne) {
    const Reference r = reference(centre, q, half, vp, view, depth);
    BoxBounds b;
    const bool visible = orientedBoxBounds(centre, q, half, vp, view, depth, b);
    ASSERT_EQ(visible, r.visible);
    if (!visible) {
        return;
    }
    EXPECT_NEAR(b.min.x, double(r.x0), kBoundTolerance);
    EXPECT_NEAR(b.min.y, double(r.y0), kBoundTolerance);
    EXPECT_NEAR(b.max.x, double(r.x1), kBoundTolerance);
    EXPECT_NEAR(b.max.y, double(r.y1), kBoundTolerance);
}

// The old way: the 8 corners projected, no clipping (only meaningful with all corners in front).
std::array<float, 4> cornerBound(glm::vec3 centre, glm::quat q, glm::vec3 half,
                                 const glm::mat4& vp) {
    const glm::mat3 r = glm::mat3_cast(q);
    float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 s((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f);
        const glm::vec4 c = vp * glm::vec4(centre + r * (s * half), 1.0f);
        const float sx = (c.x / c.w + 1.0f) * 0.5f * kView.width;
        const float sy = (1.0f - c.y / c.w) * 0.5f * kView.height;
        x0 = std::min(x0, sx), x1 = std::max(x1, sx), y0 = std::min(y0, sy), y1 = std::max(y1, sy);
    }
    return {x0, y0, x1, y1};
}

// A truck in the lane to the right: 4.5 m long (along z), 1.9 m wide, 1.6 m high, its centre
// 0.5 m in front of the driver's eye plane, so its rear half is behind the driver.
const glm::vec3 kTruckHalf(0.95f, 0.8f, 2.25f);
const glm::vec3 kTruckBeside(2.5f, 0.8f, -0.5f);

// ---- the reference checked --------------------------------------------------------------------

TEST(BoxBoundsReference, AxesAreGlmsRotation) {
    const glm::quat q = glm::normalize(glm::quat(0.9f, 0.2f, -0.3f, 0.25f));
    LD u[3][3];
    boxAxes(q, u);
    const glm::mat3 g = glm::mat3_cast(q);
    for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(double(u[k][i]), g[k][i], 1e-6) << k << "," << i;
        }
    }
}

TEST(BoxBoundsReference, AgreesWithADenseSamplingOfTheSurface) {
    const glm::mat4 vp = driverCamera();
    struct Case {
        glm::vec3 centre;
        glm::quat q;
        glm::vec3 half;
    };
    const Case cases[] = {{{0.5f, 1.0f, -15.0f}, yawDegrees(45.0f), kTruckHalf},
                          {kTruckBeside, kIdentity, kTruckHalf},
                          {kTruckBeside, yawDegrees(30.0f), kTruckHalf},
                          {{-3.0f, 1.5f, -6.0f}, glm::quat(0.8f, 0.3f, 0.4f, -0.2f), {1, 2, 0.5f}}};
    for (const Case& c : cases) {
        const Reference exact = reference(c.centre, c.q, c.half, vp);
        const Reference dense = sampled(c.centre, c.q, c.half, vp, 300);
        ASSERT_TRUE(exact.visible && dense.visible);
        // No sampled point outside the exact bound, and the samples reach it: their spacing
        // (at most 3 cm here, at 1.5 m or more from the eye: under 8 px) bounds the gap.
        EXPECT_GE(double(dense.x0), double(exact.x0) - kBoundTolerance);
        EXPECT_GE(double(dense.y0), double(exact.y0) - kBoundTolerance);
        EXPECT_LE(double(dense.x1), double(exact.x1) + kBoundTolerance);
        EXPECT_LE(double(dense.y1), double(exact.y1) + kBoundTolerance);
        EXPECT_LT(double(dense.x0 - exact.x0), 8.0);
        EXPECT_LT(double(dense.y0 - exact.y0), 8.0);
        EXPECT_LT(double(exact.x1 - dense.x1), 8.0);
        EXPECT_LT(double(exact.y1 - dense.y1), 8.0);
    }
}

// ---- the hard cases ---------------------------------------------------------------------------

TEST(BoxBounds, EntirelyInFrontIsTheProjectedCorners) {
    const glm::mat4 vp = driverCamera();
    const glm::vec3 centre(0.5f, 1.0f, -20.0f);
    const BoxBounds b = boundOf(centre, kIdentity, kTruckHalf, vp);
    EXPECT_FALSE(b.clipped);
    const auto corners = cornerBound(centre, kIdentity, kTruckHalf, vp);
    EXPECT_NEAR(b.min.x, corners[0], kBoundTolerance);
    EXPECT_NEAR(b.min.y, corners[1], kBoundTolerance);
    EXPECT_NEAR(b.max.x, corners[2], kBoundTolerance);
    EXPECT_NEAR(b.max.y, corners[3], kBoundTolerance);
    expectMatchesReference(centre, kIdentity, kTruckHalf, vp);
    // The near face (z = -17.75) is 1.9 m wide: 1.9 m at 17.75 m with 360 px per tan(30).
    const float pxPerMetre = 360.0f / (17.75f * std::tan(glm::radians(30.0f)));
    EXPECT_NEAR(b.max.x - b.min.x, 1.9f * pxPerMetre, 1e-2f);
}

TEST(BoxBounds, Rotated45DegreesIsTighterThanTheAxisAlignedBoxAround) {
    const glm::mat4 vp = driverCamera();
    const glm::vec3 centre(0.5f, 1.0f, -15.0f);
    const glm::quat q = yawDegrees(45.0f);
    const BoxBounds oriented = boundOf(centre, q, kTruckHalf, vp);
    expectMatchesReference(centre, q, kTruckHalf, vp);
    // The world-axis-aligned box around the turned one (what a bound without orientation has to
    // use to contain it) projects wider and taller.
    const glm::mat3 r = glm::mat3_cast(q);
    const glm::vec3 around = glm::abs(r[0]) * kTruckHalf.x + glm::abs(r[1]) * kTruckHalf.y +
                             glm::abs(r[2]) * kTruckHalf.z;
    const BoxBounds aabb = boundOf(centre, kIdentity, around, vp);
    EXPECT_LT(aabb.min.x, oriented.min.x - 5.0f);
    EXPECT_GT(aabb.max.x, oriented.max.x + 5.0f);
    EXPECT_LE(aabb.min.y, oriented.min.y);
    EXPECT_GE(aabb.max.y, oriented.max.y);
    // And the unturned box (orientation ignored) frames something else: the truck seen end on
    // is 1.9 m wide, turned it shows its side: wider.
    const BoxBounds unturned = boundOf(centre, kIdentity, kTruckHalf, vp);
    EXPECT_GT(oriented.max.x - oriented.min.x, unturned.max.x - unturned.min.x + 20.0f);
}

TEST(BoxBounds, TruckInTheNextLaneStraddlingTheNearPlaneReachesItsOwnEdge) {
    const glm::mat4 vp = driverCamera();
    for (float heading : {0.0f, 30.0f, -30.0f}) {
        SCOPED_TRACE(heading);
        const glm::quat q = yawDegrees(heading);
        // Some corners are behind the eye: projected as they are, they land on the wrong side
        // of the screen (x / w with w < 0 flips), which is what used to throw brackets across.
        const auto corners = cornerBound(kTruckBeside, q, kTruckHalf, vp);
        EXPECT_LT(corners[0], 0.5f * kView.width);
        const BoxBounds b = boundOf(kTruckBeside, q, kTruckHalf, vp);
        EXPECT_TRUE(b.clipped);
        EXPECT_FLOAT_EQ(b.max.x, kView.width);  // to the right edge, the truck's side
        EXPECT_GT(b.min.x, 0.5f * kView.width); // and not flipped onto the left half
        EXPECT_LT(b.min.x, b.max.x - 20.0f);    // turned away (-30) only its front corner shows
        EXPECT_GE(b.min.y, 0.0f);
        EXPECT_LE(b.max.y, kView.height);
        expectMatchesReference(kTruckBeside, q, kTruckHalf, vp);
    }
    // The same truck in the left lane mirrors it.
    const glm::vec3 left(-kTruckBeside.x, kTruckBeside.y, kTruckBeside.z);
    const BoxBounds l = boundOf(left, kIdentity, kTruckHalf, vp);
    EXPECT_FLOAT_EQ(l.min.x, 0.0f);
    EXPECT_LT(l.max.x, 0.5f * kView.width);
    expectMatchesReference(left, kIdentity, kTruckHalf, vp);
}

TEST(BoxBounds, TruckAlmostPastShowsASliverAtTheEdge) {
    // Its front 1.56 m ahead of the eye plane, its inner side 1.55 m to the right: only the
    // last few centimetres of the front corner are in view (the view's half width at depth d
    // is 1.026 d), a thin bracket at the right edge, never a full-screen one.
    const glm::mat4 vp = driverCamera();
    const glm::vec3 centre(2.5f, 0.8f, 0.69f);
    const BoxBounds b = boundOf(centre, kIdentity, kTruckHalf, vp);
    EXPECT_FLOAT_EQ(b.max.x, kView.width);
    EXPECT_GT(b.min.x, 0.9f * kView.width);
    expectMatchesReference(centre, kIdentity, kTruckHalf, vp);
}

TEST(BoxBounds, CameraInsideTheBoxGetsTheWholeViewport) {
    const glm::mat4 vp = driverCamera();
    for (glm::quat q : {kIdentity, yawDegrees(30.0f), glm::quat(0.7f, 0.4f, 0.5f, 0.3f)}) {
        const BoxBounds b =
            boundOf(kEye + glm::vec3(0.3f, -0.2f, 0.4f), q, glm::vec3(2, 1.5f, 3), vp);
        EXPECT_TRUE(b.clipped);
        EXPECT_FLOAT_EQ(b.min.x, 0.0f);
        EXPECT_FLOAT_EQ(b.min.y, 0.0f);
        EXPECT_FLOAT_EQ(b.max.x, kView.width);
        EXPECT_FLOAT_EQ(b.max.y, kView.height);
        expectMatchesReference(kEye + glm::vec3(0.3f, -0.2f, 0.4f), q, glm::vec3(2, 1.5f, 3), vp);
    }
}

TEST(BoxBounds, EntirelyBehindHasNoBound) {
    const glm::mat4 vp = driverCamera();
    // Behind, behind and beside, and just behind the near plane (0.1 m) in front of the eye.
    boundOf(glm::vec3(0.0f, 1.0f, 10.0f), kIdentity, kTruckHalf, vp, false);
    boundOf(glm::vec3(4.0f, 1.0f, 3.0f), yawDegrees(30.0f), kTruckHalf, vp, false);
    boundOf(kEye + glm::vec3(0.0f, 0.0f, -0.05f), kIdentity, glm::vec3(0.5f, 0.5f, 0.04f), vp,
            false);
    EXPECT_FALSE(reference(glm::vec3(0.0f, 1.0f, 10.0f), kIdentity, kTruckHalf, vp).visible);
}

TEST(BoxBounds, OffScreenBesideHasNoBound) {
    const glm::mat4 vp = driverCamera();
    // In front of the eye, but far to the right of the view (100 degrees off the axis) and
    // above it; and one outside two planes at once near a corner of the view, no single plane
    // having it all.
    boundOf(glm::vec3(30.0f, 1.0f, 5.0f), kIdentity, kTruckHalf, vp, false);
    boundOf(glm::vec3(0.0f, 40.0f, -20.0f), kIdentity, kTruckHalf, vp, false);
    const glm::vec3 corner(21.5f, 13.9f, -20.0f);
    expectMatchesReference(corner, yawDegrees(45.0f), glm::vec3(1.0f), vp);
}

TEST(BoxBounds, FlatSignAndSegmentAreDegenerateBoxes) {
    const glm::mat4 vp = driverCamera();
    // A sign 2 m x 1 m, no thickness, turned 30 degrees, ahead.
    const glm::vec3 sign(1.0f, 0.5f, 0.0f);
    const glm::vec3 ahead(-2.0f, 2.5f, -12.0f);
    boundOf(ahead, yawDegrees(30.0f), sign, vp);
    expectMatchesReference(ahead, yawDegrees(30.0f), sign, vp);
    // Seen edge on (its plane through the eye: normal (sin a, 0, cos a) across (2, 0, 12)
    // for tan a = -6): a line, less than a pixel wide.
    const float edgeOn = glm::degrees(std::atan(-6.0f));
    const glm::vec3 level(-2.0f, 1.2f, -12.0f);
    const BoxBounds line = boundOf(level, yawDegrees(edgeOn), sign, vp);
    EXPECT_LT(line.max.x - line.min.x, 1.0f);
    expectMatchesReference(level, yawDegrees(edgeOn), sign, vp);
    // Along the road beside the camera, straddling the near plane: clipped to the right edge.
    const glm::vec3 beside(1.2f, 1.5f, -0.5f);
    const BoxBounds b = boundOf(beside, yawDegrees(90.0f), sign, vp);
    EXPECT_TRUE(b.clipped);
    EXPECT_FLOAT_EQ(b.max.x, kView.width);
    EXPECT_GT(b.min.x, 0.5f * kView.width);
    expectMatchesReference(beside, yawDegrees(90.0f), sign, vp);
    // A pole: extent on one axis only.
    const glm::vec3 pole(0.0f, 3.0f, 0.0f);
    const BoxBounds p = boundOf(glm::vec3(3.0f, 3.0f, -10.0f), kIdentity, pole, vp);
    EXPECT_FLOAT_EQ(p.min.x, p.max.x);
    expectMatchesReference(glm::vec3(3.0f, 3.0f, -10.0f), kIdentity, pole, vp);
    expectMatchesReference(glm::vec3(1.0f, 1.0f, 0.0f),
                           yawDegrees(10.0f) * glm::angleAxis(1.0f, glm::vec3(1, 0, 0)), pole, vp);
    // No extent at all: a point marker, not a box.
    boundOf(glm::vec3(0.0f, 1.0f, -10.0f), kIdentity, glm::vec3(0.0f), vp, false);
    // A negative extent counts as 0.
    expectMatchesReference(glm::vec3(-2.0f, 2.5f, -12.0f), kIdentity, glm::vec3(1.0f, -1.0f, 0.5f),
                           vp);
}

TEST(BoxBounds, HugeDistancesAndTinyExtents) {
    // An infinite far plane, as the renderer's scenes use; 1e5 m ahead.
    const glm::mat4 vp = glm::infinitePerspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f) *
                         glm::lookAt(kEye, kEye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    // A 100 m building 1e5 m away: about 0.6 px; a car there: a few thousandths of a pixel.
    expectMatchesReference(glm::vec3(300.0f, 40.0f, -1e5f), yawDegrees(20.0f), glm::vec3(50.0f),
                           vp);
    const glm::vec3 far(300.0f, 1.0f, -1e5f);
    const BoxBounds car = boundOf(far, yawDegrees(20.0f), kTruckHalf, vp);
    expectMatchesReference(far, yawDegrees(20.0f), kTruckHalf, vp);
    const glm::vec4 c = vp * glm::vec4(far, 1.0f);
    const float cx = (c.x / c.w + 1.0f) * 0.5f * kView.width;
    EXPECT_LE(car.min.x, cx + kBoundTolerance);
    EXPECT_GE(car.max.x, cx - kBoundTolerance);
    EXPECT_LT(car.max.x - car.min.x, 0.1f);
    // A 1 mm box at 1 m, and a 1 um one.
    expectMatchesReference(kEye + glm::vec3(0.1f, 0.0f, -1.0f), kIdentity, glm::vec3(1e-3f), vp);
    expectMatchesReference(kEye + glm::vec3(0.1f, 0.0f, -1.0f), yawDegrees(45.0f), glm::vec3(1e-6f),
                           vp);
    // A guard rail 1e5 m long passing beside the camera: straddles the near plane.
    const glm::vec3 rail(1.8f, 0.5f, 0.0f), railHalf(0.1f, 0.4f, 1e5f);
    const BoxBounds r = boundOf(rail, kIdentity, railHalf, vp);
    EXPECT_FLOAT_EQ(r.max.x, kView.width);
    EXPECT_GT(r.min.x, 0.5f * kView.width);
    expectMatchesReference(rail, kIdentity, railHalf, vp);
}

TEST(BoxBounds, NonFiniteInputsGiveNoBoundAndNoNaN) {
    const glm::mat4 vp = driverCamera();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const glm::vec3 ahead(0.0f, 1.0f, -20.0f);
    boundOf(glm::vec3(nan, 1.0f, -20.0f), kIdentity, kTruckHalf, vp, false);
    boundOf(glm::vec3(0.0f, inf, -20.0f), kIdentity, kTruckHalf, vp, false);
    boundOf(ahead, kIdentity, glm::vec3(1.0f, nan, 1.0f), vp, false);
    boundOf(ahead, kIdentity, glm::vec3(inf, 1.0f, 1.0f), vp, false);
    boundOf(ahead, glm::quat(nan, 0.0f, 0.0f, 0.0f), kTruckHalf, vp, false);
    boundOf(ahead, glm::quat(1.0f, inf, 0.0f, 0.0f), kTruckHalf, vp, false);
    boundOf(ahead, glm::quat(0.0f, 0.0f, 0.0f, 0.0f), kTruckHalf, vp, false);
    glm::mat4 bad = vp;
    bad[2][1] = nan;
    boundOf(ahead, kIdentity, kTruckHalf, bad, false);
    bad = vp;
    bad[3][3] = inf;
    boundOf(ahead, kIdentity, kTruckHalf, bad, false);
    boundOf(ahead, kIdentity, kTruckHalf, glm::mat4(0.0f), false);
    boundOf(ahead, kIdentity, kTruckHalf, vp, false, Viewport{0, 0, 0, 720});
    boundOf(ahead, kIdentity, kTruckHalf, vp, false, Viewport{nan, 0, 1280, 720});
    boundOf(ahead, kIdentity, kTruckHalf, vp, false, Viewport{0, 0, inf, 720});
    // A quaternion that is not unit only turns (it is normalised): the same as the unit one.
    const BoxBounds unit = boundOf(ahead, yawDegrees(30.0f), kTruckHalf, vp);
    const glm::quat q = yawDegrees(30.0f);
    const BoxBounds scaled =
        boundOf(ahead, glm::quat(3 * q.w, 3 * q.x, 3 * q.y, 3 * q.z), kTruckHalf, vp);
    EXPECT_NEAR(unit.min.x, scaled.min.x, kBoundTolerance);
    EXPECT_NEAR(unit.max.y, scaled.max.y, kBoundTolerance);
}

// glTF orthographic camera as the renderer builds it (render/camera.cpp: glm::ortho from ymag
// and the aspect): w = 1 everywhere, and "behind" means before the near plane.
TEST(BoxBounds, OrthographicCamera) {
    const glm::mat4 vp = glm::ortho(-16.0f, 16.0f, -9.0f, 9.0f, 1.0f, 101.0f) *
                         glm::lookAt(glm::vec3(0, 5, 0), glm::vec3(0, 5, -1), glm::vec3(0, 1, 0));
    // In front: a box of 2 m at any depth is 2 * 40 px wide (1280 px over 32 m).
    const BoxBounds b = boundOf(glm::vec3(0, 5, -50), kIdentity, glm::vec3(1, 1, 1), vp);
    EXPECT_FALSE(b.clipped);
    EXPECT_NEAR(b.max.x - b.min.x, 80.0f, kBoundTolerance);
    expectMatchesReference(glm::vec3(0, 5, -50), yawDegrees(45.0f), kTruckHalf, vp);
    // Straddling the near plane (1 m in front of the eye): only the part beyond it, a
    // parallel projection, so it is the same width; turned it differs from the unclipped one.
    const glm::vec3 straddling(3, 5, -1.5f);
    const BoxBounds s = boundOf(straddling, yawDegrees(30.0f), kTruckHalf, vp);
    EXPECT_TRUE(s.clipped);
    expectMatchesReference(straddling, yawDegrees(30.0f), kTruckHalf, vp);
    const auto corners = cornerBound(straddling, yawDegrees(30.0f), kTruckHalf, vp);
    EXPECT_GT(std::fabs(s.min.x - corners[0]) + std::fabs(s.max.x - corners[2]), 5.0f);
    // Entirely before the near plane (between it and the eye, or behind the eye).
    boundOf(glm::vec3(0, 5, 10), kIdentity, kTruckHalf, vp, false);
    boundOf(glm::vec3(0, 5, -0.4f), kIdentity, glm::vec3(1, 1, 0.5f), vp, false);
}

TEST(BoxBounds, EveryDepthConventionClipsItsOwnNearPlane) {
    const glm::mat4 view = glm::lookAt(kEye, kEye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    const float fovy = glm::radians(60.0f), aspect = 16.0f / 9.0f;
    // Direct3D / Vulkan depth, and reversed Z (near at 1): the zero-to-one matrix with z -> w - z.
    const glm::mat4 zo = glm::perspectiveZO(fovy, aspect, 0.5f, 500.0f) * view;
    glm::mat4 flip(1.0f);
    flip[2][2] = -1.0f;
    flip[3][2] = 1.0f;
    const glm::mat4 reversed = flip * glm::perspectiveZO(fovy, aspect, 0.5f, 500.0f) * view;
    for (auto [matrix, depth] : {std::pair{zo, DepthConvention::ZeroToOne},
                                 std::pair{reversed, DepthConvention::ReversedZeroToOne}}) {
        expectMatchesReference(kTruckBeside, yawDegrees(30.0f), kTruckHalf, matrix, kView, depth);
        // Between the eye and the 0.5 m near plane: clipped away, nothing visible.
        BoxBounds b;
        EXPECT_FALSE(orientedBoxBounds(kEye + glm::vec3(0, 0, -0.3f), kIdentity, glm::vec3(0.1f),
                                       matrix, kView, depth, b));
        EXPECT_TRUE(orientedBoxBounds(kEye + glm::vec3(0, 0, -0.6f), kIdentity, glm::vec3(0.2f),
                                      matrix, kView, depth, b));
        EXPECT_TRUE(b.clipped);
    }
}

TEST(BoxBounds, OffsetViewportIsMappedLikeTheProjection) {
    const glm::mat4 vp = driverCamera();
    const Viewport right{640.0f, 100.0f, 640.0f, 360.0f}; // split screen
    expectMatchesReference(kTruckBeside, yawDegrees(30.0f), kTruckHalf, vp, right);
    const BoxBounds b = boundOf(kTruckBeside, kIdentity, kTruckHalf, vp, true, right);
    EXPECT_FLOAT_EQ(b.max.x, 1280.0f);
    EXPECT_GE(b.min.y, 100.0f);
}

// Random boxes (sizes 1 cm to 50 m, a quarter flat and an eighth segments, any orientation) all
// around and through a driver's camera turned every way: every one against the reference, visible
// or not; and the sphere filter.
TEST(BoxBounds, RandomBoxesMatchTheReference) {
    std::mt19937 rng(1717);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int clipped = 0, visible = 0, rejected = 0;
    constexpr int kCases = 3000;
    for (int i = 0; i < kCases; ++i) {
        const glm::vec3 eye(20.0f * u(rng), 5.0f * u(rng), 20.0f * u(rng));
        const glm::vec3 look =
            glm::normalize(glm::vec3(u(rng), 0.3f * u(rng), u(rng)) + glm::vec3(0, 0, 1e-3f));
        const glm::mat4 vp = glm::perspective(glm::radians(30.0f + 60.0f * std::fabs(u(rng))),
                                              16.0f / 9.0f, 0.1f, 1000.0f) *
                             glm::lookAt(eye, eye + look, glm::vec3(0, 1, 0));
        const float size = std::pow(10.0f, 1.5f * u(rng) + 0.2f);
        glm::vec3 half = size * glm::abs(glm::vec3(u(rng), u(rng), u(rng))) + 0.01f;
        if (i % 4 == 1) {
            half.z = 0.0f; // flat: a sign
        } else if (i % 8 == 3) {
            half.x = half.y = 0.0f; // a pole
        }
        const glm::vec3 centre =
            eye + (size + 10.0f * std::fabs(u(rng))) * glm::vec3(u(rng), 0.5f * u(rng), u(rng));
        const glm::quat q =
            glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)) + glm::quat(1e-3f, 0, 0, 0));
        SCOPED_TRACE(i);
        const Reference r = reference(centre, q, half, vp);
        BoxBounds b;
        const bool got =
            orientedBoxBounds(centre, q, half, vp, kView, DepthConvention::NegativeOneToOne, b);
        ASSERT_EQ(got, r.visible);
        // The float sphere filter never rejects a box that shows.
        const bool mayShow = BoxProjector(vp, kView).sphereMayShow(centre, glm::length(half));
        EXPECT_TRUE(mayShow || !got);
        rejected += mayShow ? 0 : 1;
        if (got) {
            ++visible;
            clipped += b.clipped ? 1 : 0;
            EXPECT_NEAR(b.min.x, double(r.x0), kBoundTolerance);
            EXPECT_NEAR(b.min.y, double(r.y0), kBoundTolerance);
            EXPECT_NEAR(b.max.x, double(r.x1), kBoundTolerance);
            EXPECT_NEAR(b.max.y, double(r.y1), kBoundTolerance);
        }
    }
    // The mix exercises both paths.
    EXPECT_GT(visible, kCases / 5);
    EXPECT_GT(clipped, kCases / 10);
    EXPECT_LT(clipped, visible);
    EXPECT_GT(rejected, kCases / 5); // and it does reject boxes well out of view
}

} // namespace
} // namespace cliphud::test
