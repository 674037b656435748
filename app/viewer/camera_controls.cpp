#include "app/viewer/camera_controls.h"

#include "app/viewer/hotkeys.h"

#include <imgui.h>

namespace cliphud {

const char* cameraModeName(CameraMode mode) {
    switch (mode) {
    case CameraMode::Orbit:
        return "orbit";
    case CameraMode::Fly:
        return "fly";
    case CameraMode::Path:
        return "path";
    }
    return "orbit";
}

void CameraControls::setMode(CameraMode mode, const Camera& current, Settings& settings) {
    if (mode == mMode) {
        return;
    }
    if (mMode == CameraMode::Path && mPath.playback()) {
        mPath.playback()->restoreSettings(settings);
    }
    if (mode == CameraMode::Fly) {
        mFly.reset(current);
    }
    mMode = mode;
}

void CameraControls::handleInput(float seconds) {
    if (mMode != CameraMode::Fly) {
        return;
    }
    const ImGuiIO& io = ImGui::GetIO();
    FlyInput in;
    if (!io.WantCaptureKeyboard) {
        // Held keys are state: the camera moves for as long as they are down.
        const FlyKeys& keys = flyKeys();
        auto down = [](int key) { return ImGui::IsKeyDown(key) ? 1.0f : 0.0f; };
        in.forward = down(keys.forward) - down(keys.back);
        in.right = down(keys.right) - down(keys.left);
        in.up = down(keys.up) - down(keys.down);
        in.fast = io.KeyShift;
    }
    if (!io.WantCaptureMouse && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        in.turnPixels = {io.MouseDelta.x, io.MouseDelta.y};
    }
    mFly.update(in, seconds);
}

Camera CameraControls::camera(const Camera& lens, const Camera& orbit, double pathSeconds,
                              Settings& settings) {
    switch (mMode) {
    case CameraMode::Orbit:
        return orbit;
    case CameraMode::Fly: {
        Camera c = mFly.camera();
        c.fovY = lens.fovY;
        return c;
    }
    case CameraMode::Path:
        return mPath.playback() ? mPath.update(pathSeconds, settings, lens) : orbit;
    }
    return orbit;
}

} // namespace cliphud
