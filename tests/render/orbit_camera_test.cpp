// Orbit control: starts where the given camera is, never flips over the poles, zoom and pan
// keep the view direction.

#include "render/orbit_camera.h"
#include "render/yaw_pitch.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

TEST(OrbitCamera, ResetReproducesTheStartCamera) {
    Camera start;
    start.eye = {3, 4, 12};
    start.target = {1, 0, -2};
    OrbitCamera orbit(start);
    Camera c = orbit.camera();
    EXPECT_NEAR(glm::distance(c.eye, start.eye), 0.0f, 1e-4f);
    EXPECT_EQ(c.target, start.target);
}

TEST(OrbitCamera, PitchStopsShortOfThePoles) {
    Camera start;
    OrbitCamera orbit(start);
    orbit.rotate(0.0f, 1e6f);
    EXPECT_NEAR(orbit.pitch(), glm::radians(89.0f), 1e-5f);
    glm::vec3 dir = glm::normalize(orbit.camera().eye - orbit.camera().target);
    EXPECT_LT(dir.y, 1.0f); // not straight up: lookAt stays well defined
    orbit.rotate(0.0f, -2e6f);
    EXPECT_NEAR(orbit.pitch(), -glm::radians(89.0f), 1e-5f);
}

TEST(OrbitCamera, ZoomScalesDistanceAndKeepsDirection) {
    Camera start;
    start.eye = {0, 0, 10};
    start.target = {0, 0, 0};
    OrbitCamera orbit(start);
    orbit.zoom(1.0f);
    EXPECT_NEAR(orbit.distance(), 9.0f, 1e-4f);
    EXPECT_NEAR(orbit.camera().eye.z, 9.0f, 1e-4f);
    orbit.zoom(-1e9f);
    EXPECT_LE(orbit.distance(), 1e6f);
}

TEST(OrbitCamera, PanMovesTargetSideways) {
    Camera start;
    start.eye = {0, 0, 10};
    start.target = {0, 0, 0};
    start.fovY = glm::radians(90.0f);
    OrbitCamera orbit(start);
    // 100 px right at 10 m with a 90 degree fov on a 200 px viewport: 10 m of world.
    orbit.pan(100.0f, 0.0f, 200.0f);
    EXPECT_NEAR(orbit.camera().target.x, -10.0f, 1e-3f); // the scene follows the mouse
    EXPECT_NEAR(orbit.camera().target.y, 0.0f, 1e-4f);
}

TEST(YawPitch, RoundTripsDirectionsAndClampsAtThePoles) {
    EXPECT_NEAR(yawPitchOf({0, 0, -1}).yaw, 0.0f, 1e-6f); // 0 looks down -Z
    EXPECT_NEAR(yawPitchOf({1, 0, 0}).yaw, glm::radians(90.0f), 1e-6f);
    EXPECT_NEAR(yawPitchOf({0, 3, -3}).pitch, glm::radians(45.0f), 1e-6f);
    for (glm::vec3 d : {glm::vec3(3, 4, 12), glm::vec3(-1, -2, 0.5f), glm::vec3(0, 0.2f, 5)}) {
        glm::vec3 back = directionOf(yawPitchOf(d * 7.0f));
        EXPECT_NEAR(glm::distance(back, glm::normalize(d)), 0.0f, 1e-5f);
    }
    EXPECT_NEAR(yawPitchOf({0, 1, 0}).pitch, kMaxCameraPitch, 1e-6f);
    EXPECT_NEAR(yawPitchOf({0, -1, 0}).pitch, -kMaxCameraPitch, 1e-6f);
    YawPitch none = yawPitchOf(glm::vec3(0.0f));
    EXPECT_EQ(none.yaw, 0.0f);
    EXPECT_EQ(none.pitch, 0.0f);
}

TEST(OrbitCamera, MeasuresTheEyeFromTheTargetWithTheSharedAngles) {
    Camera start;
    start.eye = {3, 4, 12};
    start.target = {1, 0, -2};
    OrbitCamera orbit(start);
    YawPitch expected = yawPitchOf(start.eye - start.target);
    EXPECT_NEAR(orbit.yaw(), expected.yaw, 1e-6f);
    EXPECT_NEAR(orbit.pitch(), expected.pitch, 1e-6f);
}

} // namespace
} // namespace cliphud::test
