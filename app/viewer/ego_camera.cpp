#include "app/viewer/ego_camera.h"

#include <glm/gtc/quaternion.hpp>

namespace cliphud {

Camera egoCamera(const TrackedObject& ego, const Camera& lens) {
    Camera c = lens;
    c.orthographic = false;
    const glm::quat q = glm::normalize(ego.orientation);
    const glm::vec3 up = q * glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 forward = q * glm::vec3(0.0f, 0.0f, -1.0f);
    c.eye = ego.position + up * (kEgoEyeHeight - ego.halfExtent.y);
    c.target = c.eye + forward * 10.0f;
    c.up = up;
    return c;
}

} // namespace cliphud
