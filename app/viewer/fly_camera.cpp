#include "app/viewer/fly_camera.h"

#include "render/yaw_pitch.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {
constexpr float kRadiansPerPixel = 0.004f;
} // namespace

void FlyCamera::reset(const Camera& start) {
    mBase = start;
    mEye = start.eye;
    YawPitch look = yawPitchOf(start.target - start.eye);
    mYaw = look.yaw;
    mPitch = look.pitch;
}

glm::vec3 FlyCamera::forward() const {
    return directionOf({mYaw, mPitch});
}

void FlyCamera::update(const FlyInput& input, float seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0f) {
        return;
    }
    seconds = std::min(seconds, 0.25f); // a stalled frame must not throw the camera far away
    mYaw += input.turnPixels.x * kRadiansPerPixel;
    mYaw = std::remainder(mYaw, glm::two_pi<float>());
    mPitch = std::clamp(mPitch - input.turnPixels.y * kRadiansPerPixel, -kMaxCameraPitch,
                        kMaxCameraPitch);
    glm::vec3 f = forward();
    glm::vec3 right = glm::normalize(glm::vec3(std::cos(mYaw), 0.0f, std::sin(mYaw)));
    glm::vec3 move = f * std::clamp(input.forward, -1.0f, 1.0f) +
                     right * std::clamp(input.right, -1.0f, 1.0f) +
                     glm::vec3(0.0f, 1.0f, 0.0f) * std::clamp(input.up, -1.0f, 1.0f);
    float length = glm::length(move);
    if (length > 1.0f) {
        move /= length;
    }
    mEye += move * mSpeed * (input.fast ? 4.0f : 1.0f) * seconds;
}

Camera FlyCamera::camera() const {
    Camera c = mBase;
    c.eye = mEye;
    c.target = mEye + forward() * 10.0f;
    c.up = glm::vec3(0.0f, 1.0f, 0.0f);
    return c;
}

} // namespace cliphud
