#pragma once
// A perspective camera given by eye, target and up. OpenGL conventions: right-handed view
// space looking down -Z, clip depth in [-1, 1]. zFar = 0 means an infinite far plane.

#include "render/scene/scene.h"

#include <glm/glm.hpp>

namespace cliphud {

struct Camera {
    glm::vec3 eye{0.0f, 2.0f, 8.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovY = glm::radians(60.0f);
    float zNear = 0.1f;
    float zFar = 1000.0f;

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
};

// The scene's first glTF camera if it has one placed by a node, else a view that frames
// the scene's bounds from slightly above.
Camera defaultCamera(const Scene& scene);

// The glTF camera `index` as placed by its node; the scene's own aspect ratio is ignored so the
// picture fills the viewport.
Camera cameraFromScene(const Scene& scene, int index);

} // namespace cliphud
