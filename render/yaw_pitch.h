#pragma once
// Yaw and pitch of a direction, and back, in the one convention every camera controller uses:
// yaw turns about world +Y, 0 looks along -Z and positive turns toward +X; pitch is the
// elevation, positive up. directionOf(yawPitchOf(d)) is d normalised wherever |pitch| stays
// inside the limit. Header-only: two short functions the controllers call once per frame.

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace cliphud {

// Controllers keep pitch this far from the poles: lookAt with up = +Y degenerates at +-90.
constexpr float kMaxCameraPitch = glm::radians(89.0f);

struct YawPitch {
    float yaw = 0.0f;   // radians
    float pitch = 0.0f; // radians
};

// The angles of `direction` (any length), pitch clamped to +-maxPitch. A zero vector has no
// direction: it gives yaw 0 and pitch 0 (looking down -Z), so a controller never starts on NaN.
inline YawPitch yawPitchOf(glm::vec3 direction, float maxPitch = kMaxCameraPitch) {
    float length = glm::length(direction);
    glm::vec3 d = length > 0.0f ? direction / length : glm::vec3(0.0f, 0.0f, -1.0f);
    YawPitch a;
    a.yaw = std::atan2(d.x, -d.z);
    a.pitch = std::clamp(std::asin(std::clamp(d.y, -1.0f, 1.0f)), -maxPitch, maxPitch);
    return a;
}

// The unit vector that has these angles.
inline glm::vec3 directionOf(YawPitch a) {
    float c = std::cos(a.pitch);
    return {std::sin(a.yaw) * c, std::sin(a.pitch), -std::cos(a.yaw) * c};
}

} // namespace cliphud
