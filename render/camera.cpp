#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace cliphud {

glm::mat4 Camera::view() const {
    return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    if (zFar <= 0.0f) {
        return glm::infinitePerspective(fovY, aspect, zNear);
    }
    return glm::perspective(fovY, aspect, zNear, zFar);
}

Camera cameraFromScene(const Scene& scene, int index) {
    const CameraInfo& info = scene.cameras.at(std::size_t(index));
    Camera cam;
    cam.fovY = info.yfov;
    cam.zNear = info.zNear;
    cam.zFar = info.zFar;
    if (info.node >= 0) {
        const glm::mat4& world = scene.nodes[std::size_t(info.node)].world;
        cam.eye = glm::vec3(world[3]);
        glm::vec3 forward = -glm::normalize(glm::vec3(world[2]));
        cam.up = glm::normalize(glm::vec3(world[1]));
        // glTF cameras have no target; one 10 m ahead gives the orbit control a useful pivot.
        cam.target = cam.eye + forward * 10.0f;
    } else {
        cam.eye = glm::vec3(0.0f);
        cam.target = glm::vec3(0.0f, 0.0f, -1.0f);
    }
    return cam;
}

Camera defaultCamera(const Scene& scene) {
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        if (scene.cameras[i].node >= 0) {
            return cameraFromScene(scene, int(i));
        }
    }
    Camera cam;
    Bounds b = scene.bounds();
    if (b.empty) {
        return cam;
    }
    float radius = std::max(b.radius(), 1e-3f);
    float distance = radius / std::sin(cam.fovY * 0.5f);
    cam.target = b.centre();
    cam.eye = b.centre() + glm::normalize(glm::vec3(0.0f, 0.5f, 1.0f)) * distance;
    cam.zNear = std::max(distance - radius, distance * 1e-3f) * 0.5f;
    cam.zFar = (distance + radius) * 2.0f;
    return cam;
}

} // namespace cliphud
