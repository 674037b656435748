#pragma once
// Fly camera for the viewer: WASD moves in the view direction, Q/E down and up, Shift goes
// four times faster; mouse drags turn it (yaw about world +Y, pitch kept inside +-89 degrees so
// the view never flips). Speed follows the scene's size.

#include "render/camera.h"

#include <glm/glm.hpp>

namespace cliphud {

struct FlyInput {
    float forward = 0.0f; // -1..1 (W minus S)
    float right = 0.0f;   // D minus A
    float up = 0.0f;      // E minus Q
    bool fast = false;
    glm::vec2 turnPixels{0.0f}; // mouse movement while dragging
};

class FlyCamera {
public:
    void reset(const Camera& start);
    void setSpeed(float metresPerSecond) { mSpeed = metresPerSecond; }
    float speed() const { return mSpeed; }
    void update(const FlyInput& input, float seconds);
    Camera camera() const;

    float yaw() const { return mYaw; }
    float pitch() const { return mPitch; }

private:
    glm::vec3 forward() const;

    Camera mBase;
    glm::vec3 mEye{0.0f};
    float mYaw = 0.0f;   // radians, 0 looks down -Z
    float mPitch = 0.0f; // radians, positive looks up
    float mSpeed = 10.0f;
};

} // namespace cliphud
