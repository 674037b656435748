#pragma once
// The camera the HUD tests lay markers out with: 60 degrees vertical field of view at 16:9,
// near 0.1 m, far 1 km, standing at `eye` and looking down -z with +y up, so an object at
// (0, eye.y, -d) sits at the viewport's centre.

#include "overlay/marker_layout.h"

#include <glm/gtc/matrix_transform.hpp>

namespace cliphud::test {

inline HudCamera forwardCamera(glm::vec3 eye, Viewport viewport = {0.0f, 0.0f, 1280.0f, 720.0f}) {
    HudCamera c;
    c.viewProj = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 1000.0f) *
                 glm::lookAt(eye, eye + glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    c.eye = eye;
    c.viewport = viewport;
    return c;
}

} // namespace cliphud::test
