// The named hard cases of projectAndClip. Each states the exact expected projectAndClip result and,
// beside it, what the per-axis clamp baseline ProjectAndClipToViewport (projection_baseline.h) does
// with the same input, so the suite reads as a list of where the baseline fails. Camera for most
// cases (scenes.h): identity view, OpenGL depth, focal scales 1, near 0.1, far 100, 1920x1080:
// world (X, Y, Z) has NDC (X / -Z, Y / -Z), clip w = -Z, and NDC (u, v) is pixel (960 + 960 u, 540
// - 540 v).

#include "expect.h"
#include "reference.h"
#include "scenes.h"

#include "overlay/camera_relative.h"
#include "overlay/hysteresis.h"
#include "overlay/projection.h"
#include "overlay/projection_double.h"
#include "overlay/projection_baseline.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace cliphud::test {
namespace {

ClipResult clip(const glm::vec3& p, const Viewport& vp = kFullHd, const ClipOptions& o = {}) {
    return projectAndClip(p, glUnit(), vp, o);
}

BaselineResult baseline(const glm::vec3& p, const Viewport& vp = kFullHd) {
    return projectAndClipBaseline(p, glUnit(), vp);
}

// OpenGL viewport depth of a point straight ahead at distance d, from the matrix's own floats.
double glDepth(const glm::mat4& m, double d) {
    const double z = double(m[2][2]) * -d + double(m[3][2]);
    return 0.5 * (z / d) + 0.5;
}

TEST(HardCase, DeadCentre) {
    const ClipResult r = clip({0, 0, -5});
    // At the safe centre the direction is undefined: the documented fallback (0, 1).
    expectClip(r, {true, false, {960, 540}, {0, 1}});
    EXPECT_NEAR(r.depth, glDepth(glUnit(), 5), 1e-6);
    const BaselineResult s = baseline({0, 0, -5});
    expectBaseline(s, true, {960, 540});
}

TEST(HardCase, ExactlyOnFrustumEdge) {
    // x == w and y == -w exactly: inside (the test is <=), on the pixel edge exactly.
    const ClipResult right = clip({5, 0, -5});
    expectClip(right, {true, false, {1920, 540}, {1, 0}});
    EXPECT_EQ(right.screen.x, 1920.0f);
    const ClipResult corner = clip({5, -5, -5});
    EXPECT_TRUE(corner.wasInside);
    EXPECT_EQ(corner.screen.x, 1920.0f);
    EXPECT_EQ(corner.screen.y, 1080.0f);
    // The baseline agrees on the edge.
    expectBaseline(baseline({5, 0, -5}), true, {1920, 540});
    expectBaseline(baseline({5, -5, -5}), true, {1920, 1080});
}

TEST(HardCase, OneTenThousandthOutside) {
    // NDC x = 1.0001: outside, on the right edge at the centre height.
    const ClipResult r = clip({5.0005f, 0, -5});
    expectClip(r, {false, false, {1920, 540}, {1, 0}});
    EXPECT_EQ(r.screen.x, 1920.0f);
    // 1e-4 inside instead: inside at 960 + 960 * 0.9999.
    expectClip(clip({4.9995f, 0, -5}), {true, false, {1919.904f, 540}, {1, 0}});
    // The baseline gets this one right: clamping x alone is exact when y is 0.
    expectBaseline(baseline({5.0005f, 0, -5}), false, {1920, 540});
}

TEST(HardCase, NdcThreeHalfLandsAtOneSixth) {
    // NDC (3, 0.5): the ray from the centre leaves through x = 1 at y = 0.5 / 3 = 1/6,
    // pixel (1920, 540 - 540 / 6) = (1920, 450). Direction in pixels: (3 * 960, -0.5 * 540).
    expectClip(clip({15, 2.5f, -5}), {false, false, {1920, 450}, {2880, -270}});
    // The baseline clamps each axis on its own: NDC (1, 0.5), pixel (1920, 270), off the line.
    expectBaseline(baseline({15, 2.5f, -5}), false, {1920, 270});
}

TEST(HardCase, ThroughACorner) {
    // NDC (2, 2) runs through the top-right corner: exactly the corner.
    const ClipResult r = clip({10, 10, -5});
    expectClip(r, {false, false, {1920, 0}, {1920, -1080}});
    EXPECT_EQ(r.screen.x, 1920.0f);
    EXPECT_EQ(r.screen.y, 0.0f);
    // NDC (2, 1.5) passes just below it: x edge at y = 540 - 1.5 * 540 / 2 = 135.
    expectClip(clip({10, 7.5f, -5}), {false, false, {1920, 135}, {1920, -810}});
    // The baseline lands on the corner in both cases.
    expectBaseline(baseline({10, 10, -5}), false, {1920, 0});
    expectBaseline(baseline({10, 7.5f, -5}), false, {1920, 0});
}

TEST(HardCase, Viewport21By9) {
    const Viewport wide{0, 0, 2560, 1080};
    // NDC (3, 0.5) again: still NDC (1, 1/6) -> (2560, 450); direction (3 * 1280, -0.5 * 540).
    expectClip(clip({15, 2.5f, -5}, wide), {false, false, {2560, 450}, {3840, -270}});
    expectBaseline(baseline({15, 2.5f, -5}, wide), false, {2560, 270});
}

TEST(HardCase, StraightBehind) {
    // x = y = 0, w = -5: the documented place, bottom centre pointing down.
    const ClipResult r = clip({0, 0, 5});
    expectClip(r, {false, true, {960, 1080}, {0, 1}});
    EXPECT_EQ(r.screen.y, 1080.0f);
    // The baseline: for w < 0 every clamp range is inverted, so x and y always end at w and every
    // point behind the eye lands on NDC (1, 1), the top-right corner, depth maxZ.
    const BaselineResult s = baseline({0, 0, 5});
    expectBaseline(s, false, {1920, 0});
    EXPECT_EQ(s.depth, 1.0f);
}

TEST(HardCase, BehindLeftGoesToLeftEdge) {
    expectClip(clip({-3, 0, 5}), {false, true, {0, 540}, {-1, 0}});
    // Behind, left and a little low: still the left edge, a little low.
    expectClip(clip({-3, -0.5f, 5}),
               {false, true, {0, 540 + 0.5f * 540 * 960 / (3 * 960)}, {-3 * 960, 0.5 * 540}});
    expectBaseline(baseline({-3, 0, 5}), false, {1920, 0});
}

TEST(HardCase, BehindAboveGoesToTopEdge) {
    expectClip(clip({0, 3, 5}), {false, true, {960, 0}, {0, -1}});
    expectBaseline(baseline({0, 3, 5}), false, {1920, 0});
}

TEST(HardCase, WExactlyZero) {
    // On the eye plane: d = (2 * 960, -1 * 540) with no division by w; x edge at t = 1/2,
    // y = 540 - 270. Not in front of the eye, so behind.
    expectClip(clip({2, 1, 0}), {false, true, {1920, 270}, {1920, -540}});
    // The baseline clamps x and y to 0 and divides 0 by 0.
    const BaselineResult s = baseline({2, 1, 0});
    EXPECT_FALSE(s.wasInside);
    EXPECT_TRUE(std::isnan(s.screen.x));
    EXPECT_TRUE(std::isnan(s.screen.y));
}

TEST(HardCase, WTinyPositive) {
    // w = +1e-30, just in front of the eye plane: same place as w = 0, continuous.
    expectClip(clip({2, 1, -1e-30f}), {false, false, {1920, 270}, {1920, -540}});
    // The baseline clamps both axes to w: the top-right corner.
    expectBaseline(baseline({2, 1, -1e-30f}), false, {1920, 0});
}

TEST(HardCase, WTinyNegative) {
    // w = -1e-30, just behind: same place again, now flagged behind.
    expectClip(clip({2, 1, 1e-30f}), {false, true, {1920, 270}, {1920, -540}});
    expectBaseline(baseline({2, 1, 1e-30f}), false, {1920, 0});
}

TEST(HardCase, BetweenEyeAndNearPlane) {
    // Distance 0.05 < near 0.1, image at NDC (0.4, 0.2): outside, so on the border along the ray
    // through the image: d = (0.02 * 960, -0.01 * 540), x edge at y = 540 - 270.
    expectClip(clip({0.02f, 0.01f, -0.05f}), {false, false, {1920, 270}, {19.2, -5.4}});
    // The baseline flags it outside but leaves it at its image, inside the screen.
    expectBaseline(baseline({0.02f, 0.01f, -0.05f}), false, {1344, 432});
}

TEST(HardCase, BeyondFarPlane) {
    // Distance 200 > far 100, image at NDC (0.1, 0.05): border along the same ray.
    expectClip(clip({20, 10, -200}), {false, false, {1920, 270}, {19200, -5400}});
    expectBaseline(baseline({20, 10, -200}), false, {1056, 513});
}

TEST(HardCase, InfiniteFarPlaneAt1e7) {
    const glm::mat4 infinite =
        perspective(DepthConvention::NegativeOneToOne, 1, 1, 0.1f, 0, Far::Infinite);
    ClipOptions o;
    o.infiniteFarPlane = true;
    // NDC (0.1, 0) at distance 1e7: inside, depth 1 - 1e-8, which rounds to 1.
    const ClipResult r = projectAndClip({1e6f, 0, -1e7f}, infinite, kFullHd, o);
    expectClip(r, {true, false, {1056, 540}, {1, 0}});
    EXPECT_NEAR(r.depth, 1.0, 1e-6);
    EXPECT_TRUE(projectAndClip({1e6f, 0, -1e30f}, infinite, kFullHd, o).wasInside);

    // An "infinite" matrix whose far limit rounded one float ulp short of infinity (m22 below -1,
    // as -(f + n) / (f - n) can round): z passes w beyond ~1.7e6. Without the option that reads
    // as beyond the far plane; with it the point stays inside, depth clamped to 1.
    glm::mat4 rounded = infinite;
    rounded[2][2] = -(1.0f + std::numeric_limits<float>::epsilon());
    const ClipResult strict = projectAndClip({1e6f, 0, -1e7f}, rounded, kFullHd);
    expectClip(strict, {false, false, {1920, 540}, {1, 0}});
    const ClipResult lenient = projectAndClip({1e6f, 0, -1e7f}, rounded, kFullHd, o);
    expectClip(lenient, {true, false, {1056, 540}, {1, 0}});
    EXPECT_EQ(lenient.depth, 1.0f);

    // The baseline has no notion of an infinite far plane: inside for the exact matrix (z rounds to
    // w in float), outside and left at its image for the rounded one.
    expectBaseline(projectAndClipBaseline({1e6f, 0, -1e7f}, infinite, kFullHd), true, {1056, 540});
    expectBaseline(projectAndClipBaseline({1e6f, 0, -1e7f}, rounded, kFullHd), false, {1056, 540});
}

TEST(HardCase, ReversedZ) {
    const glm::mat4 m = perspective(DepthConvention::ReversedZeroToOne, 1, 1, 0.1f, 100);
    ClipOptions o;
    o.depth = DepthConvention::ReversedZeroToOne;
    // Distance 10: depth z / w with z = 10 * m22... near maps to 1, far to 0.
    const ClipResult mid = projectAndClip({0, 0, -10}, m, kFullHd, o);
    expectClip(mid, {true, false, {960, 540}, {0, 1}});
    const double z = double(m[2][2]) * -10.0 + double(m[3][2]);
    EXPECT_NEAR(mid.depth, z / 10.0, 1e-7);
    EXPECT_NEAR(mid.depth, 0.1 * 90 / (10 * 99.9), 1e-6);
    // Closer than near (z > w) and beyond far (z < 0): outside, on the border.
    expectClip(projectAndClip({0.02f, 0.01f, -0.05f}, m, kFullHd, o),
               {false, false, {1920, 270}, {19.2, -5.4}});
    expectClip(projectAndClip({20, 10, -200}, m, kFullHd, o),
               {false, false, {1920, 270}, {19200, -5400}});
    // Reversed Z is a [0, w] range, so the baseline's depth rule happens to fit; its outside points
    // stay at their images.
    const BaselineResult s = projectAndClipBaseline({0, 0, -10}, m, kFullHd);
    expectBaseline(s, true, {960, 540});
    EXPECT_NEAR(s.depth, z / 10.0, 1e-6);
    expectBaseline(projectAndClipBaseline({0.02f, 0.01f, -0.05f}, m, kFullHd), false, {1344, 432});
    expectBaseline(projectAndClipBaseline({20, 10, -200}, m, kFullHd), false, {1056, 513});
}

TEST(HardCase, OpenGlMidDepth) {
    // Distance 0.15, between near (0.1) and the OpenGL depth midpoint (~0.2): clip z < 0, NDC
    // z ~ -1/3, still well inside the view volume.
    const ClipResult r = clip({0.03f, 0, -0.15f});
    expectClip(r, {true, false, {1152, 540}, {1, 0}});
    EXPECT_NEAR(r.depth, glDepth(glUnit(), 0.15), 1e-6);
    EXPECT_NEAR(r.depth, 1.0 / 3.0, 1e-3);
    // The baseline's [0, w] depth rule clamps z: reported outside although it is visible.
    const BaselineResult s = baseline({0.03f, 0, -0.15f});
    expectBaseline(s, false, {1152, 540});
    EXPECT_EQ(s.depth, 0.0f);
}

// A camera far from the origin, as a double view matrix, and a target 10 m in front of it.
struct FarCamera {
    glm::dmat4 view;
    glm::dmat4 projection;
    glm::dvec3 eye;
    glm::dvec3 forward, right, up;
};

FarCamera farCamera(const glm::dvec3& eye) {
    FarCamera c;
    c.eye = eye;
    c.forward = glm::normalize(glm::dvec3(0.3, -0.1, -1.0));
    c.view = glm::lookAt(eye, eye + c.forward, glm::dvec3(0, 1, 0));
    c.right = glm::dvec3(glm::transpose(c.view)[0]);
    c.up = glm::dvec3(glm::transpose(c.view)[1]);
    c.projection = glm::dmat4(
        perspective(DepthConvention::NegativeOneToOne, 1.2f, 1.2f * 16 / 9, 0.1f, 10000));
    return c;
}

double pixelError(const ClipResult& r, const ReferenceResult& ref) {
    return double(
        std::hypot((long double)r.screen.x - ref.screenX, (long double)r.screen.y - ref.screenY));
}

TEST(HardCase, CameraAt1e7) {
    const FarCamera cam = farCamera({1e7 + 0.37, 3e6 - 0.21, -2e6 + 0.13});
    const glm::dvec3 target = cam.eye + 10.0 * cam.forward + 3.3 * cam.right + 0.7 * cam.up;
    const glm::dmat4 viewProj = cam.projection * cam.view;
    const ReferenceResult ref = referenceProject(target, viewProj, kFullHd);
    ASSERT_TRUE(ref.wasInside);

    // Camera-relative: within 0.5 px of the double reference (in fact within 1e-3 px).
    const ClipResult relative = projectAndClipCameraRelative(
        target, cameraPosition(cam.view), viewProjAtOrigin(cam.view, cam.projection), kFullHd);
    EXPECT_TRUE(relative.wasInside);
    EXPECT_LT(pixelError(relative, ref), 1e-3);
    // Full double: also exact.
    EXPECT_LT(pixelError(projectAndClipDouble(target, viewProj, kFullHd), ref), 1e-3);

    // Plain float: the world point is quantised to 1 m and the matrix's translation too. The
    // float path is exact for the numbers it was given (it matches the reference evaluated on
    // the rounded inputs), which are tens of pixels away from the truth.
    const glm::vec3 roundedTarget(target);
    const glm::mat4 roundedViewProj(viewProj);
    const ClipResult plain = projectAndClip(roundedTarget, roundedViewProj, kFullHd);
    const ReferenceResult ofRounded = referenceProject(roundedTarget, roundedViewProj, kFullHd);
    EXPECT_LT(pixelError(plain, ofRounded), 1e-2);
    EXPECT_GT(pixelError(plain, ref), 5.0);

    // The baseline takes the same float inputs and is off by the same amount.
    const BaselineResult s = projectAndClipBaseline(roundedTarget, roundedViewProj, kFullHd);
    EXPECT_TRUE(s.wasInside);
    EXPECT_GT(std::hypot(s.screen.x - double(ref.screenX), s.screen.y - double(ref.screenY)), 5.0);
}

TEST(HardCase, MillimetrePerFrameAt1e6) {
    const FarCamera cam = farCamera({1e6 + 0.25, 2e5 + 0.1, -3e5 - 0.3});
    const glm::dvec3 eye = cameraPosition(cam.view);
    const glm::mat4 atOrigin = viewProjAtOrigin(cam.view, cam.projection);
    const glm::dmat4 viewProj = cam.projection * cam.view;
    const glm::mat4 floatViewProj(viewProj);

    double relativeWorst = 0, relativeStepWorst = 0, floatWorst = 0, floatStepWorst = 0;
    double baselineStepWorst = 0;
    ReferenceResult previousRef;
    ClipResult previousRelative, previousFloat;
    BaselineResult previousBaseline{};
    for (int frame = 0; frame < 200; ++frame) {
        const glm::dvec3 target =
            eye + 10.0 * cam.forward + (2.0 + 0.001 * frame) * cam.right + 0.5 * cam.up;
        const ReferenceResult ref = referenceProject(target, viewProj, kFullHd);
        const ClipResult relative = projectAndClipCameraRelative(target, eye, atOrigin, kFullHd);
        const ClipResult plain = projectAndClip(glm::vec3(target), floatViewProj, kFullHd);
        const BaselineResult s = projectAndClipBaseline(glm::vec3(target), floatViewProj, kFullHd);
        ASSERT_TRUE(ref.wasInside && relative.wasInside && plain.wasInside);
        relativeWorst = std::max(relativeWorst, pixelError(relative, ref));
        floatWorst = std::max(floatWorst, pixelError(plain, ref));
        if (frame > 0) {
            // Frame-to-frame motion against the reference motion (about 0.1 px per frame).
            const double refStep = double(ref.screenX - previousRef.screenX);
            relativeStepWorst = std::max(
                relativeStepWorst,
                std::fabs(double(relative.screen.x - previousRelative.screen.x) - refStep));
            floatStepWorst =
                std::max(floatStepWorst,
                         std::fabs(double(plain.screen.x - previousFloat.screen.x) - refStep));
            baselineStepWorst =
                std::max(baselineStepWorst,
                         std::fabs(double(s.screen.x - previousBaseline.screen.x) - refStep));
        }
        previousRef = ref, previousRelative = relative, previousFloat = plain, previousBaseline = s;
    }
    EXPECT_LT(relativeWorst, 0.5);
    EXPECT_LT(relativeStepWorst, 0.01); // no jitter
    // Float positions at 1e6 move in 1/16 m steps: the marker sits still, then jumps ~5 px.
    EXPECT_GT(floatWorst, 0.5);
    EXPECT_GT(floatStepWorst, 0.5);
    EXPECT_GT(baselineStepWorst, 0.5);
}

TEST(HardCase, TenthPixelOscillationHysteresis) {
    // Target alternating 0.1 px inside and 0.1 px outside the right edge (pixel 1920 -/+ 0.1).
    auto at = [](double px) { return glm::vec3(float(5.0 * (px - 960.0) / 960.0), 0.0f, -5.0f); };
    MarkerHysteresis state;
    int rawToggles = 0, stableToggles = 0, baselineToggles = 0;
    bool lastRaw = true, lastStable = true, lastBaseline = true;
    for (int frame = 0; frame < 20; ++frame) {
        const glm::vec3 p = at(frame % 2 == 0 ? 1919.9 : 1920.1);
        const ClipResult raw = clip(p);
        const ClipResult stable = projectAndClipStable(state, p, glUnit(), kFullHd);
        const BaselineResult s = baseline(p);
        EXPECT_EQ(raw.wasInside, frame % 2 == 0);
        EXPECT_TRUE(stable.wasInside);
        EXPECT_NEAR(stable.screen.x, frame % 2 == 0 ? 1919.9 : 1920.1, 1e-2);
        if (frame > 0) {
            rawToggles += raw.wasInside != lastRaw;
            stableToggles += stable.wasInside != lastStable;
            baselineToggles += s.wasInside != lastBaseline;
        }
        lastRaw = raw.wasInside, lastStable = stable.wasInside, lastBaseline = s.wasInside;
    }
    EXPECT_EQ(rawToggles, 19);
    EXPECT_EQ(stableToggles, 0);
    EXPECT_EQ(baselineToggles, 19); // the baseline flickers like any memoryless test

    // Beyond the 1 px threshold it does leave, and re-enters only 1 px inside.
    EXPECT_FALSE(projectAndClipStable(state, at(1921.5), glUnit(), kFullHd).wasInside);
    EXPECT_FALSE(projectAndClipStable(state, at(1919.5), glUnit(), kFullHd).wasInside);
    EXPECT_TRUE(projectAndClipStable(state, at(1918.5), glUnit(), kFullHd).wasInside);
}

// Yaw about +y by a (radians), with exact zeros off the rotation plane.
glm::mat4 yaw(double a) {
    glm::mat4 m(1.0f);
    m[0][0] = float(std::cos(a));
    m[2][0] = float(std::sin(a));
    m[0][2] = float(-std::sin(a));
    m[2][2] = float(std::cos(a));
    return m;
}

TEST(HardCase, NearlyBehindTinyRotations) {
    // Target straight behind; the camera yaws +/-0.01 degrees every frame.
    const glm::vec3 target{0, 0, 10};
    const double a = 0.01 * 3.14159265358979323846 / 180.0;
    MarkerHysteresis state;
    for (int frame = 0; frame < 20; ++frame) {
        const double sign = frame % 2 == 0 ? 1.0 : -1.0;
        const glm::mat4 viewProj = glUnit() * yaw(sign * a);
        // Raw: the lateral offset flips sign, so the marker jumps between the side edges.
        const ClipResult raw = projectAndClip(target, viewProj, kFullHd);
        expectClip(raw, {false, true, {sign > 0 ? 1920.0f : 0.0f, 540}, {sign, 0}});
        // Stable: it started inside the behind cone, so it holds the straight-behind place.
        const ClipResult stable = projectAndClipStable(state, target, viewProj, kFullHd);
        expectClip(stable, {false, true, {960, 1080}, {0, 1}});
        // The baseline: top-right corner whatever the rotation.
        expectBaseline(projectAndClipBaseline(target, viewProj, kFullHd), false, {1920, 0});
    }
}

TEST(HardCase, AsymmetricSafeArea) {
    ClipOptions o;
    o.safeArea = {100, 50, 20, 200}; // left, top, right, bottom
    // Safe rectangle x in [100, 1900], y in [50, 880]; centre (1000, 465), half extents
    // (900, 415); viewport centre minus safe centre = (-40, 75).
    // NDC (3, 0.5) has its image at (3840, 270): from (1000, 465) that is (2840, -195); the ray
    // meets x = 1900 at y = 465 - 195 * 900 / 2840.
    expectClip(clip({15, 2.5f, -5}, kFullHd, o),
               {false, false, {1900, float(465 - 195.0 * 900 / 2840)}, {2840, -195}});
    // Behind-left: lateral offset only, so the left safe edge at the safe centre's height.
    expectClip(clip({-3, 0, 5}, kFullHd, o), {false, true, {100, 465}, {-1, 0}});
    // Straight behind: bottom centre of the safe rectangle.
    expectClip(clip({0, 0, 5}, kFullHd, o), {false, true, {1000, 880}, {0, 1}});
    // Visible points keep their real position, even in the inset margin; direction still from
    // the safe centre.
    expectClip(clip({0, 0, -5}, kFullHd, o), {true, false, {960, 540}, {-40, 75}});
    expectClip(clip({4.95f, 0, -5}, kFullHd, o), {true, false, {1910.4f, 540}, {910.4, 75}});
    // The baseline knows no safe area.
    expectBaseline(baseline({15, 2.5f, -5}), false, {1920, 270});
}

TEST(HardCase, SplitScreenViewportOffset) {
    const Viewport rightHalf{960, 0, 960, 1080};
    expectClip(clip({0, 0, -5}, rightHalf), {true, false, {1440, 540}, {0, 1}});
    // NDC (3, 0.5) in a 960 px wide viewport: d = (3 * 480, -0.5 * 540), x edge at 450.
    expectClip(clip({15, 2.5f, -5}, rightHalf), {false, false, {1920, 450}, {1440, -270}});
    // Behind-left: this viewport's own left edge.
    expectClip(clip({-3, 0, 5}, rightHalf), {false, true, {960, 540}, {-1, 0}});
    const Viewport bottomHalf{0, 540, 1920, 540};
    expectClip(clip({0, 0, -5}, bottomHalf), {true, false, {960, 810}, {0, 1}});
    expectClip(clip({0, 0, 5}, bottomHalf), {false, true, {960, 1080}, {0, 1}});
    // The baseline applies the offset to what it computes.
    expectBaseline(baseline({0, 0, -5}, rightHalf), true, {1440, 540});
    expectBaseline(baseline({15, 2.5f, -5}, rightHalf), false, {1920, 270});
    expectBaseline(baseline({-3, 0, 5}, rightHalf), false, {1920, 0});
}

TEST(HardCase, NanInput) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    expectInvalid(clip({nan, 0, -5}), {960, 540});
    expectInvalid(clip({0, 0, nan}), {960, 540});
    // The baseline: every comparison with NaN is false, so nothing is clamped and it reports the
    // point inside, at NaN.
    const BaselineResult s = baseline({nan, 0, -5});
    EXPECT_TRUE(s.wasInside);
    EXPECT_TRUE(std::isnan(s.screen.x));
}

TEST(HardCase, InfInput) {
    const float inf = std::numeric_limits<float>::infinity();
    expectInvalid(clip({inf, 0, -5}), {960, 540});
    expectInvalid(clip({0, -inf, -5}), {960, 540});
    // The baseline: 0 * Inf makes w NaN, so again nothing is clamped: "inside", at NaN.
    const BaselineResult s = baseline({inf, 0, -5});
    EXPECT_TRUE(s.wasInside);
    EXPECT_TRUE(std::isnan(s.screen.x));
}

TEST(HardCase, NonFiniteMatrix) {
    glm::mat4 m = glUnit();
    m[1][0] = std::numeric_limits<float>::quiet_NaN();
    expectInvalid(projectAndClip({0, 0, -5}, m, kFullHd), {960, 540});
    const BaselineResult s = projectAndClipBaseline({0, 1, -5}, m, kFullHd);
    EXPECT_TRUE(std::isnan(s.screen.x));
}

TEST(HardCase, DegenerateMatrix) {
    // The zero matrix maps everything to the homogeneous zero vector, which is no point.
    const glm::mat4 zero(0.0f);
    expectInvalid(projectAndClip({1, 2, -5}, zero, kFullHd), {960, 540});
    // A matrix with no w row puts everything on the eye plane: w = 0, placed by (x, y) alone.
    glm::mat4 flat = glUnit();
    flat[2][3] = 0;
    expectClip(projectAndClip({15, 2.5f, -5}, flat, kFullHd),
               {false, true, {1920, 450}, {15 * 960, -2.5 * 540}});
    // The baseline divides 0 by 0 and calls it inside.
    const BaselineResult s = projectAndClipBaseline({1, 2, -5}, zero, kFullHd);
    EXPECT_TRUE(s.wasInside);
    EXPECT_TRUE(std::isnan(s.screen.x));
    EXPECT_TRUE(std::isnan(projectAndClipBaseline({15, 2.5f, -5}, flat, kFullHd).screen.x));
}

TEST(HardCase, CameraRoll90) {
    // Camera rolled 90 degrees: eye x = -world y, eye y = world x.
    glm::mat4 roll(0.0f);
    roll[0][1] = 1;  // world x -> eye y
    roll[1][0] = -1; // world y -> eye -x
    roll[2][2] = 1;
    roll[3][3] = 1;
    const glm::mat4 m = glUnit() * roll;
    // World-up and behind is eye-left and behind: the left edge, not the top.
    expectClip(projectAndClip({0, 3, 5}, m, kFullHd), {false, true, {0, 540}, {-1, 0}});
    // World-up in front, far out: left edge too.
    expectClip(projectAndClip({0, 15, -5}, m, kFullHd), {false, false, {0, 540}, {-1, 0}});
    // World +x in front appears above the centre: NDC (0, 0.6).
    expectClip(projectAndClip({3, 0, -5}, m, kFullHd), {true, false, {960, 216}, {0, -1}});
    expectBaseline(projectAndClipBaseline({0, 3, 5}, m, kFullHd), false, {1920, 0});
    expectBaseline(projectAndClipBaseline({0, 15, -5}, m, kFullHd), false, {0, 540});
    expectBaseline(projectAndClipBaseline({3, 0, -5}, m, kFullHd), true, {960, 216});
}

TEST(HardCase, ZeroSizeViewport) {
    // Nothing can be drawn: invalid, parked at the viewport's origin.
    const Viewport empty{10, 20, 0, 0};
    expectInvalid(clip({0, 0, -5}, empty), {10, 20});
    expectInvalid(clip({15, 2.5f, -5}, empty), {10, 20});
    // The baseline maps everything to (x, y) and calls the centre inside.
    expectBaseline(baseline({0, 0, -5}, empty), true, {10, 20});
}

} // namespace
} // namespace cliphud::test
