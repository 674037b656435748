#include "app/viewer/camera_controls.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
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

const char* cameraHotkeysText() {
    return "  C             camera mode: orbit, fly, path playback\n"
           "  W A S D       fly: forward, left, back, right\n"
           "  Q E           fly: down, up (Shift: 4x faster)\n"
           "  left drag     fly: look around\n"
           "  P             path: play or pause\n"
           "  K             path: add a key from the current camera (record)\n";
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

bool CameraControls::handleInput(const Camera& current, Settings& settings, float seconds) {
    const ImGuiIO& io = ImGui::GetIO();
    bool recorded = false;
    if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_C)) {
            setMode(CameraMode((int(mMode) + 1) % 3), current, settings);
        }
        if (ImGui::IsKeyPressed(GLFW_KEY_P) && mPath.playback()) {
            mPath.playback()->setPlaying(!mPath.playback()->playing());
        }
        if (ImGui::IsKeyPressed(GLFW_KEY_K)) {
            mPath.addKey(current, settings);
            recorded = true;
        }
    }
    if (mMode == CameraMode::Fly) {
        FlyInput in;
        if (!io.WantCaptureKeyboard) {
            auto down = [](int key) { return ImGui::IsKeyDown(key) ? 1.0f : 0.0f; };
            in.forward = down(GLFW_KEY_W) - down(GLFW_KEY_S);
            in.right = down(GLFW_KEY_D) - down(GLFW_KEY_A);
            in.up = down(GLFW_KEY_E) - down(GLFW_KEY_Q);
            in.fast = io.KeyShift;
        }
        if (!io.WantCaptureMouse && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
            in.turnPixels = {io.MouseDelta.x, io.MouseDelta.y};
        }
        mFly.update(in, seconds);
    }
    return recorded;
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
