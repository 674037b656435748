// Camera-relative helpers: the split into eye position and rotation-only matrix is exact enough
// that projecting world - eye with it equals projecting world with the full double matrix.

#include "expect.h"
#include "reference.h"
#include "scenes.h"

#include "overlay/camera_relative.h"
#include "overlay/projection_double.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace cliphud::test {
namespace {

TEST(CameraRelative, CameraPositionOfLookAt) {
    const glm::dvec3 eye{1e7 + 0.123, -4e6 + 0.5, 2.5e6 - 0.25};
    const glm::dmat4 view = glm::lookAt(eye, eye + glm::dvec3(1, 2, -3), glm::dvec3(0, 1, 0));
    const glm::dvec3 back = cameraPosition(view);
    EXPECT_NEAR(back.x, eye.x, 1e-7);
    EXPECT_NEAR(back.y, eye.y, 1e-7);
    EXPECT_NEAR(back.z, eye.z, 1e-7);
}

TEST(CameraRelative, MatchesFullDoubleProjection) {
    const glm::dvec3 eye{-3e6, 1e5, 7e6};
    const glm::dmat4 view = glm::lookAt(eye, eye + glm::dvec3(-1, 0.2, 0.4), glm::dvec3(0, 1, 0));
    const glm::dmat4 proj(perspective(DepthConvention::ZeroToOne, 1.1f, 1.9f, 0.05f, 5000));
    const glm::mat4 atOrigin = viewProjAtOrigin(view, proj);
    ClipOptions o;
    o.depth = DepthConvention::ZeroToOne;
    for (int i = 0; i < 200; ++i) {
        const double t = i / 199.0;
        const glm::dvec3 world =
            eye + glm::dvec3(-50 + 20 * t, -5 + 10 * t, 30 * std::sin(9 * t)) * (1 + 3 * t);
        const ReferenceResult ref = referenceProject(world, proj * view, kFullHd, o);
        const ClipResult relative = projectAndClipCameraRelative(world, eye, atOrigin, kFullHd, o);
        const ClipResult full = projectAndClipDouble(world, proj * view, kFullHd, o);
        ASSERT_TRUE(ref.valid);
        EXPECT_EQ(relative.wasInside, ref.wasInside);
        EXPECT_EQ(full.wasInside, ref.wasInside);
        EXPECT_LT(std::hypot(relative.screen.x - double(ref.screenX),
                             relative.screen.y - double(ref.screenY)),
                  1e-2);
        EXPECT_LT(
            std::hypot(full.screen.x - double(ref.screenX), full.screen.y - double(ref.screenY)),
            1e-3);
    }
}

TEST(CameraRelative, ToCameraRelativeSubtractsInDouble) {
    const glm::dvec3 eye{1e8, 0, -1e8};
    const glm::dvec3 world[] = {eye + glm::dvec3(0.001, 0, 0), eye + glm::dvec3(0, -2.5, 1e-4)};
    glm::vec3 out[2];
    toCameraRelative(world, 2, eye, out);
    // Double keeps 1e8 + 0.001 to within half an ulp of 1e8 (7.5e-9); float would lose it all.
    EXPECT_NEAR(out[0].x, 0.001f, 1e-8f);
    EXPECT_FLOAT_EQ(out[1].y, -2.5f);
    EXPECT_NEAR(out[1].z, 1e-4f, 1e-8f);
}

TEST(CameraRelative, NonFiniteWorldIsInvalid) {
    const glm::dmat4 view(1.0);
    const glm::mat4 atOrigin = viewProjAtOrigin(view, glm::dmat4(glUnit()));
    expectInvalid(projectAndClipCameraRelative({std::nan(""), 0, -5}, {0, 0, 0}, atOrigin, kFullHd),
                  {960, 540});
    expectInvalid(projectAndClipDouble({0, 0, -5}, glm::dmat4(0.0), kFullHd), {960, 540});
}

} // namespace
} // namespace cliphud::test
