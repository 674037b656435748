// Property tests: >= 10^6 deterministic random points (fixed seed), a third of them adversarial
// (huge, tiny, subnormal, near w = 0, straight behind, on frustum edges, random bit patterns,
// NaN/Inf), over random cameras, depth conventions, viewports and safe areas. Checked against the
// long double reference in reference.h:
//  * never NaN or Inf in any field, direction always unit;
//  * valid exactly when the reference says so;
//  * outside points exactly on the safe rectangle's border, inside points in the viewport;
//  * classification, position and depth match the reference wherever the reference is not within
//    float rounding of a boundary;
//  * direction within 0.01 degrees of the reference;
//  * projectAndClipBatch bit for bit equal to projectAndClip.

#include "expect.h"
#include "reference.h"
#include "scenes.h"

#include "overlay/projection.h"
#include "overlay/projection_batch.h"
#include "overlay/projection_baseline.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <limits>
#include <random>
#include <vector>

#ifndef CLIPHUD_PROPERTY_POINTS
#define CLIPHUD_PROPERTY_POINTS 1000000
#endif

namespace cliphud::test {
namespace {

constexpr std::size_t kPoints = CLIPHUD_PROPERTY_POINTS;
constexpr std::size_t kPointsPerScene = 64;
constexpr double kMaxDirectionErrorRad = 0.01 * 3.14159265358979323846 / 180.0;

class Random {
public:
    explicit Random(std::uint64_t seed) : mEngine(seed) {}
    double uniform(double lo, double hi) {
        return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(mEngine);
    }
    double logUniform(double lo10, double hi10) { return std::pow(10.0, uniform(lo10, hi10)); }
    double signedLog(double lo10, double hi10) {
        return (chance(0.5) ? -1.0 : 1.0) * logUniform(lo10, hi10);
    }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(mEngine); }
    float anyBits() {
        const std::uint32_t bits = std::uint32_t(mEngine());
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }

private:
    std::mt19937_64 mEngine;
};

enum class CameraKind { Perspective, Orthographic, Generic, ClipSpace, NonFinite };

struct Scene {
    CameraKind kind;
    glm::mat4 viewProj;
    glm::dmat3 toWorld; // eye-space directions to world
    glm::dvec3 eye;
    Viewport viewport;
    ClipOptions options;
};

glm::dmat3 randomRotation(Random& rng) {
    const glm::dquat q = glm::normalize(
        glm::dquat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    return glm::mat3_cast(q);
}

Scene randomScene(Random& rng) {
    Scene s;
    // Viewport: common sizes, random sizes down to 1 px, offsets for split screens, and now and
    // then an empty one.
    const float sizes[][2] = {{1920, 1080}, {2560, 1080}, {3840, 2160}, {1280, 720}, {800, 1280}};
    if (rng.chance(0.6)) {
        const auto& sz = sizes[rng.pick(5)];
        s.viewport = {0, 0, sz[0], sz[1]};
    } else {
        s.viewport = {float(rng.uniform(-1000, 4000)), float(rng.uniform(-1000, 4000)),
                      float(rng.logUniform(0, 4)), float(rng.logUniform(0, 4))};
    }
    if (rng.chance(0.01)) {
        s.viewport.width = 0;
    }
    const float w = s.viewport.width, h = s.viewport.height;
    if (rng.chance(0.5)) {
        s.options.safeArea = {float(rng.uniform(0, 0.4 * w)), float(rng.uniform(0, 0.4 * h)),
                              float(rng.uniform(0, 0.4 * w)), float(rng.uniform(0, 0.4 * h))};
    } else if (rng.chance(0.2)) {
        s.options.safeArea = {float(rng.uniform(0, w)), float(rng.uniform(0, h)),
                              float(rng.uniform(0, w)), float(rng.uniform(0, h))}; // may overlap
    }
    const DepthConvention conventions[] = {DepthConvention::NegativeOneToOne,
                                           DepthConvention::ZeroToOne,
                                           DepthConvention::ReversedZeroToOne};
    s.options.depth = conventions[rng.pick(3)];
    const bool infinite = rng.chance(0.3);
    s.options.infiniteFarPlane = infinite || rng.chance(0.1);

    s.toWorld = randomRotation(rng);
    const int eyeKind = rng.pick(10);
    s.eye = eyeKind < 4 ? glm::dvec3(0.0)
            : eyeKind < 7
                ? glm::dvec3(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100))
            : eyeKind < 9
                ? glm::dvec3(rng.signedLog(5, 7), rng.signedLog(5, 7), rng.signedLog(5, 7))
                : glm::dvec3(rng.signedLog(15, 20), rng.uniform(-1, 1), 0.0);

    const double r = rng.uniform(0, 1);
    s.kind = r < 0.70    ? CameraKind::Perspective
             : r < 0.80  ? CameraKind::Orthographic
             : r < 0.90  ? CameraKind::Generic
             : r < 0.998 ? CameraKind::ClipSpace
                         : CameraKind::NonFinite;

    glm::dmat4 proj(0.0);
    if (s.kind == CameraKind::Perspective || s.kind == CameraKind::NonFinite) {
        const double fovy = rng.uniform(0.1, 2.2);
        const double aspect = h > 0 ? double(w) / h : 1.0;
        const float sy = float(1.0 / std::tan(fovy / 2));
        const float sx = float(sy / aspect);
        const float n = float(rng.logUniform(-3, 0));
        const float f = float(n * rng.logUniform(1, 6));
        proj = glm::dmat4(
            perspective(s.options.depth, sx, sy, n, f, infinite ? Far::Infinite : Far::Finite));
    } else if (s.kind == CameraKind::Orthographic) {
        const double half = rng.logUniform(-1, 3);
        proj = glm::dmat4(1.0);
        proj[0][0] = 1 / half;
        proj[1][1] = (h > 0 ? double(w) / h : 1.0) / half;
        proj[2][2] = -1.0 / rng.logUniform(0, 4);
        proj[3][2] = s.options.depth == DepthConvention::NegativeOneToOne ? 0.0 : 0.5;
    }
    if (s.kind == CameraKind::Generic) {
        glm::mat4 m;
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k)
                m[c][k] = rng.chance(0.2) ? 0.0f : float(rng.signedLog(-3, 3));
        s.viewProj = m;
    } else if (s.kind == CameraKind::ClipSpace) {
        // World coordinates are clip coordinates (x, y, w) with z = w / 2: drives w directly to
        // zero, subnormals, huge values.
        glm::mat4 m(0.0f);
        m[0][0] = 1;
        m[1][1] = 1;
        m[2][2] = 0.5f;
        m[2][3] = 1;
        s.viewProj = m;
    } else {
        glm::dmat4 view(glm::transpose(s.toWorld));
        view[3] = glm::dvec4(-(glm::transpose(s.toWorld) * s.eye), 1.0);
        s.viewProj = glm::mat4(proj * view);
        if (s.kind == CameraKind::NonFinite) {
            s.viewProj[rng.pick(4)][rng.pick(4)] = rng.chance(0.5)
                                                       ? std::numeric_limits<float>::infinity()
                                                       : std::numeric_limits<float>::quiet_NaN();
        }
    }
    return s;
}

glm::vec3 randomPoint(Random& rng, const Scene& s) {
    auto fromEye = [&](double x, double y, double z) {
        return glm::vec3(s.eye + s.toWorld * glm::dvec3(x, y, z));
    };
    if (s.kind == CameraKind::ClipSpace) {
        const double pick = rng.uniform(0, 1);
        const float x = float(rng.chance(0.1) ? 0.0 : rng.signedLog(-40, 38));
        const float y = float(rng.chance(0.1) ? 0.0 : rng.signedLog(-40, 38));
        const float wClip = pick < 0.3   ? float(rng.signedLog(-45, -20))
                            : pick < 0.4 ? (rng.chance(0.5) ? 0.0f : -0.0f)
                            : pick < 0.7 ? float(rng.signedLog(-3, 3))
                                         : float(rng.signedLog(-40, 38));
        return {x, y, wClip};
    }
    const double distance = rng.logUniform(-2, 4);
    switch (rng.pick(12)) {
    case 0: // near the eye plane
        return fromEye(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.signedLog(-30, -3));
    case 1: // straight or nearly straight behind
        return fromEye(rng.chance(0.5) ? 0.0 : rng.signedLog(-30, -3),
                       rng.chance(0.5) ? 0.0 : rng.signedLog(-30, -3), distance);
    case 2: { // on or next to a frustum edge, in NDC units
        const double edge = (rng.chance(0.5) ? 1.0 : -1.0) *
                            (1.0 + (rng.chance(0.3) ? 0.0 : rng.signedLog(-9, -3)));
        const double other = rng.uniform(-1.2, 1.2);
        const glm::dvec4 c =
            rng.chance(0.5) ? glm::dvec4(edge, other, 0, 1) : glm::dvec4(other, edge, 0, 1);
        // Back-project with the float matrix in double: lands within rounding of the edge.
        const glm::dmat4 inv = glm::inverse(glm::dmat4(s.viewProj));
        const glm::dvec4 p = inv * (c * distance + glm::dvec4(0, 0, 0.5 * distance, 0));
        return p.w != 0 ? glm::vec3(glm::dvec3(p) / p.w) : glm::vec3(0.0f);
    }
    case 3: // huge
        return {float(rng.signedLog(20, 38)), float(rng.signedLog(20, 38)),
                float(rng.signedLog(20, 38))};
    case 4: // tiny and subnormal
        return {float(rng.signedLog(-45, -20)), float(rng.signedLog(-45, -20)),
                float(rng.signedLog(-45, -20))};
    case 5: // any bit pattern (occasionally NaN or Inf)
        return {rng.anyBits(), rng.anyBits(), rng.anyBits()};
    case 6: { // one non-finite component
        glm::vec3 p = fromEye(rng.uniform(-5, 5), rng.uniform(-5, 5), -distance);
        const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                             std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity()};
        p[rng.pick(3)] = bad[rng.pick(3)];
        return p;
    }
    case 7: // at the camera (rounded): everything near zero, cancellation at large eyes
        return glm::vec3(s.eye);
    default: { // ordinary: any direction, any distance
        const glm::dvec3 d =
            glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
        return fromEye(d.x * distance, d.y * distance, d.z * distance);
    }
    }
}

bool sameBits(float a, float b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

struct Tally {
    std::size_t points = 0, nonFinite = 0, notUnit = 0, validMismatch = 0, invalidNotCanonical = 0;
    std::size_t offBorder = 0, insideOffViewport = 0, classMismatch = 0, behindMismatch = 0;
    std::size_t positionMismatch = 0, depthMismatch = 0, directionMismatch = 0;
    std::size_t directionSkipped = 0, ambiguous = 0, batchMismatch = 0;
    std::size_t outside = 0, behind = 0, invalid = 0;
    std::size_t baselineNonFinite = 0, baselineOffLine = 0;
    double worstDirectionRad = 0, worstPositionPx = 0;
    std::vector<std::string> examples; // the first failures, printed when a check fails
};

// Counts a failed check and keeps the first few for the failure message.
void fail(std::size_t& counter, const char* what, const glm::vec3& p, const Scene& s,
          const ClipResult& r, const ReferenceResult& ref, Tally& t) {
    ++counter;
    if (t.examples.size() < 10) {
        const glm::dvec4 c = glm::dmat4(s.viewProj) * glm::dvec4(glm::dvec3(p), 1.0);
        const SafeRect safe = safeRectangle(s.viewport, s.options.safeArea);
        char line[768];
        std::snprintf(line, sizeof line,
                      "%s: kind %d p (%g %g %g) clip (%g %g %g %g) got screen (%.9g %.9g) dir "
                      "(%.9g %.9g) inside %d; reference (%.9Lg %.9Lg) dir (%.9Lg %.9Lg) inside %d; "
                      "safe x [%.9g, %.9g] y [%.9g, %.9g]",
                      what, int(s.kind), p.x, p.y, p.z, c.x, c.y, c.z, c.w, r.screen.x, r.screen.y,
                      r.direction.x, r.direction.y, int(r.wasInside), ref.screenX, ref.screenY,
                      ref.dirX, ref.dirY, int(ref.wasInside), safe.left, safe.right, safe.top,
                      safe.bottom);
        t.examples.push_back(line);
    }
}

double angleBetween(double ax, double ay, double bx, double by) {
    return std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by);
}

void checkPoint(const glm::vec3& p, const Scene& s, const ClipResult& r, Tally& t) {
    const ReferenceResult ref = referenceProject(p, s.viewProj, s.viewport, s.options);
    ++t.points;
    t.invalid += !r.valid;
    t.outside += r.valid && !r.wasInside;
    t.behind += r.behind;
    if (!allFinite(r)) {
        fail(t.nonFinite, "non-finite", p, s, r, ref, t);
    }
    if (!(std::fabs(std::hypot(r.direction.x, r.direction.y) - 1.0) <= 1e-6)) {
        fail(t.notUnit, "direction not unit", p, s, r, ref, t);
    }
    if (r.valid != ref.valid) {
        fail(t.validMismatch, "valid", p, s, r, ref, t);
    }
    if (!r.valid) {
        if (r.wasInside || r.behind || r.depth != 0 || r.direction != glm::vec2(0, 1) ||
            std::fabs(r.screen.x - ref.screenX) > 1e-3L ||
            std::fabs(r.screen.y - ref.screenY) > 1e-3L) {
            fail(t.invalidNotCanonical, "invalid not canonical", p, s, r, ref, t);
        }
        return;
    }
    if (!ref.valid) {
        return;
    }
    const Viewport& vp = s.viewport;
    const SafeRect safe = safeRectangle(vp, s.options.safeArea);
    if (!r.wasInside) {
        const bool onX = (r.screen.x == safe.left || r.screen.x == safe.right) &&
                         r.screen.y >= safe.top && r.screen.y <= safe.bottom;
        const bool onY = (r.screen.y == safe.top || r.screen.y == safe.bottom) &&
                         r.screen.x >= safe.left && r.screen.x <= safe.right;
        if (!(onX || onY)) {
            fail(t.offBorder, "outside but off the border", p, s, r, ref, t);
        }
    } else {
        if (!(r.screen.x >= vp.x && r.screen.x <= vp.x + vp.width && r.screen.y >= vp.y &&
              r.screen.y <= vp.y + vp.height && r.depth >= 0 && r.depth <= 1)) {
            fail(t.insideOffViewport, "inside but off the viewport", p, s, r, ref, t);
        }
    }

    const bool unambiguous = !ref.insideAmbiguous;
    t.ambiguous += !unambiguous;
    if (unambiguous) {
        if (r.wasInside != ref.wasInside) {
            fail(t.classMismatch, "wasInside", p, s, r, ref, t);
        }
    }
    if (!ref.behindAmbiguous) {
        if (r.behind != ref.behind) {
            fail(t.behindMismatch, "behind", p, s, r, ref, t);
        }
    }
    // |d| above 1e-11 of the terms it is summed from: double resolves it to ~1e-5 rad.
    const bool wellConditioned = ref.directionConditioning > 1e-11L;
    if (ref.dirX == 0 && ref.dirY == 1 && ref.directionConditioning == 0) {
        if (r.direction != glm::vec2(0, 1)) {
            fail(t.directionMismatch, "no-direction fallback", p, s, r, ref, t);
        }
    } else if (wellConditioned) {
        const double err =
            angleBetween(r.direction.x, r.direction.y, double(ref.dirX), double(ref.dirY));
        t.worstDirectionRad = std::max(t.worstDirectionRad, err);
        if (!(err <= kMaxDirectionErrorRad)) {
            fail(t.directionMismatch, "direction", p, s, r, ref, t);
        }
    } else {
        ++t.directionSkipped;
    }
    // A safe rectangle collapsed to a line is met at its centre by every ray except one exactly
    // parallel to it: there a direction error within the 6.1e-5 rad allowed can move the point
    // along the whole line, so no position check for rays that close to parallel.
    const SafeRect sr = safe;
    const bool collapsed = sr.left == sr.right || sr.top == sr.bottom;
    const bool nearlyAxial = std::fabs(ref.dirX) < 1e-4L || std::fabs(ref.dirY) < 1e-4L;
    if (unambiguous && r.wasInside == ref.wasInside && (r.wasInside || wellConditioned) &&
        !(collapsed && nearlyAxial && !r.wasInside)) {
        // Float-level tolerances: the fast path computes in float (the exact path is far better
        // than this). Inside: NDC errs by at most ~2^-20 of the rows' |terms| over w. Outside:
        // the filter bounds the direction error by 6.1e-5 rad, which moves a border point by
        // that much of its distance from the safe centre.
        const double base =
            2e-3 + 4e-6 * (std::fabs(vp.x) + std::fabs(vp.y) + vp.width + vp.height);
        const double ndcError = r.wasInside ? double(std::ldexp(ref.termScale, -20) / ref.w) : 0;
        const double tol = r.wasInside ? base + ndcError * (vp.width + vp.height)
                                       : base + 1e-4 * (vp.width + vp.height);
        const double err = double(std::hypot(r.screen.x - ref.screenX, r.screen.y - ref.screenY));
        t.worstPositionPx = std::max(t.worstPositionPx, err);
        if (!(err <= tol)) {
            fail(t.positionMismatch, "position", p, s, r, ref, t);
        }
        if (r.wasInside && !(std::fabs(r.depth - ref.depth) <= 1e-6 + 2 * ndcError)) {
            fail(t.depthMismatch, "depth", p, s, r, ref, t);
        }
    }

    // What the baseline does with the same point, for the record.
    const BaselineResult baseline = projectAndClipBaseline(p, s.viewProj, vp);
    t.baselineNonFinite += !(std::isfinite(baseline.screen.x) && std::isfinite(baseline.screen.y));
    if (!ref.wasInside && unambiguous && wellConditioned && std::isfinite(baseline.screen.x)) {
        t.baselineOffLine += std::hypot(baseline.screen.x - double(ref.screenX),
                                        baseline.screen.y - double(ref.screenY)) > 1.0;
    }
}

constexpr BatchIsa kIsas[] = {BatchIsa::Baseline, BatchIsa::Avx2, BatchIsa::Avx512};

TEST(Property, MillionRandomAndAdversarialPoints) {
    Random rng(0x5eed0003u);
    Tally t;
    std::vector<glm::vec3> points(kPointsPerScene);
    std::vector<ClipResult> scalar(kPointsPerScene);
    std::vector<float> sx(kPointsPerScene), sy(kPointsPerScene), dx(kPointsPerScene),
        dy(kPointsPerScene), depth(kPointsPerScene);
    std::vector<std::uint8_t> flags(kPointsPerScene);
    const ClipBatchOutput out{sx.data(), sy.data(),    dx.data(),
                              dy.data(), depth.data(), flags.data()};
    std::size_t scenes = 0;
    while (t.points < kPoints) {
        const Scene s = randomScene(rng);
        ++scenes;
        for (std::size_t i = 0; i < kPointsPerScene; ++i) {
            points[i] = randomPoint(rng, s);
            scalar[i] = projectAndClip(points[i], s.viewProj, s.viewport, s.options);
            checkPoint(points[i], s, scalar[i], t);
        }
        // Every vector instruction set this CPU has, each bit for bit equal to the scalar call.
        const BatchIsa isa = kIsas[scenes % 3];
        projectAndClipBatch(points.data(), points.size(), s.viewProj, s.viewport, s.options, out,
                            isa);
        for (std::size_t i = 0; i < kPointsPerScene; ++i) {
            const ClipResult& a = scalar[i];
            const bool same =
                sameBits(a.screen.x, sx[i]) && sameBits(a.screen.y, sy[i]) &&
                sameBits(a.direction.x, dx[i]) && sameBits(a.direction.y, dy[i]) &&
                sameBits(a.depth, depth[i]) &&
                flags[i] == ((a.valid ? kClipValid : 0) | (a.wasInside ? kClipWasInside : 0) |
                             (a.behind ? kClipBehind : 0));
            t.batchMismatch += !same;
        }
    }

    ASSERT_GE(t.points, kPoints);
    for (const std::string& e : t.examples) {
        ADD_FAILURE() << e;
    }
    EXPECT_EQ(t.nonFinite, 0u);
    EXPECT_EQ(t.notUnit, 0u);
    EXPECT_EQ(t.validMismatch, 0u);
    EXPECT_EQ(t.invalidNotCanonical, 0u);
    EXPECT_EQ(t.offBorder, 0u);
    EXPECT_EQ(t.insideOffViewport, 0u);
    EXPECT_EQ(t.classMismatch, 0u);
    EXPECT_EQ(t.behindMismatch, 0u);
    EXPECT_EQ(t.positionMismatch, 0u);
    EXPECT_EQ(t.depthMismatch, 0u);
    EXPECT_EQ(t.directionMismatch, 0u);
    EXPECT_EQ(t.batchMismatch, 0u);
    // The checks must have had something to check: every kind of point occurs in bulk.
    EXPECT_GT(t.outside, t.points / 5);
    EXPECT_GT(t.behind, t.points / 10);
    EXPECT_GT(t.invalid, t.points / 100);
    EXPECT_LT(t.directionSkipped, t.points / 1000);
    EXPECT_LT(t.ambiguous, t.points / 10);
    EXPECT_GT(t.baselineNonFinite, 0u);
    EXPECT_GT(t.baselineOffLine, t.points / 20);

    RecordProperty("points", int(t.points));
    RecordProperty("widest_batch_isa", int(batchIsa()));
    std::printf("%zu points in %zu scenes: %zu outside, %zu behind, %zu invalid, %zu within "
                "rounding of a boundary, %zu ill-conditioned directions skipped\n"
                "worst direction error %.3g deg, worst position error %.3g px\n"
                "baseline on the same points: %zu non-finite, %zu outside points > 1 px off the "
                "line to the target\n",
                t.points, scenes, t.outside, t.behind, t.invalid, t.ambiguous, t.directionSkipped,
                t.worstDirectionRad * 180 / 3.14159265358979323846, t.worstPositionPx,
                t.baselineNonFinite, t.baselineOffLine);
}

} // namespace
} // namespace cliphud::test
