#include "app/viewer/fly_camera.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {
constexpr float kRadiansPerPixel = 0.004f;
const float kMaxPitch = glm::radians(89.0f);
} // namespace

void FlyCamera::reset(const Camera& start) {
    mBase = start;
    mEye = start.eye;
    glm::vec3 f = start.target - start.eye;
    float length = glm::length(f);
    f = length > 0.0f ? f / length : glm::vec3(0.0f, 0.0f, -1.0f);
    mYaw = std::atan2(f.x, -f.z);
    mPitch = std::clamp(std::asin(std::clamp(f.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
}

glm::vec3 FlyCamera::forward() const {
    return {std::sin(mYaw) * std::cos(mPitch), std::sin(mPitch),
            -std::cos(mYaw) * std::cos(mPitch)};
}

void FlyCamera::update(const FlyInput& input, float seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0f) {
        return;
    }
    seconds = std::min(seconds, 0.25f); // a stalled frame must not throw the camera far away
    mYaw += input.turnPixels.x * kRadiansPerPixel;
    mYaw = std::remainder(mYaw, glm::two_pi<float>());
    mPitch = std::clamp(mPitch - input.turnPixels.y * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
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
