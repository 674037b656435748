// Orbit control: starts where the given camera is, never flips over the poles, zoom and pan
// keep the view direction.

#include "render/orbit_camera.h"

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

} // namespace
} // namespace cliphud::test
