#include "overlay/camera_relative.h"

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace cliphud {

glm::mat4 viewProjAtOrigin(const glm::dmat4& view, const glm::dmat4& projection) {
    glm::dmat4 rotation = view;
    rotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    return glm::mat4(projection * rotation);
}

glm::dvec3 cameraPosition(const glm::dmat4& view) {
    // Not -R^T t: the inverse also holds for views that scale.
    return glm::dvec3(glm::inverse(view)[3]);
}

ClipResult projectAndClipCameraRelative(const glm::dvec3& world, const glm::dvec3& camera,
                                        const glm::mat4& viewProjAtOrigin, const Viewport& viewport,
                                        const ClipOptions& options) {
    return projectAndClip(glm::vec3(world - camera), viewProjAtOrigin, viewport, options);
}

void toCameraRelative(const glm::dvec3* world, std::size_t count, const glm::dvec3& camera,
                      glm::vec3* out) {
    for (std::size_t i = 0; i < count; ++i) {
        out[i] = glm::vec3(world[i] - camera);
    }
}

} // namespace cliphud
