#pragma once
// The viewer's camera modes and their keys: orbit (the mouse, handled by the view command),
// fly (WASD + mouse drag) and path playback (the PathSession's pose and events). Reads input
// from ImGui and leaves mouse and keys to ImGui when it wants them.

#include "app/viewer/fly_camera.h"
#include "app/viewer/path_session.h"
#include "render/camera.h"
#include "render/settings.h"

namespace cliphud {

enum class CameraMode { Orbit, Fly, Path };
const char* cameraModeName(CameraMode mode);

class CameraControls {
public:
    CameraMode mode() const { return mMode; }
    // Switches mode, starting the fly camera where `current` is; leaving path mode undoes the
    // path's events.
    void setMode(CameraMode mode, const Camera& current, Settings& settings);

    FlyCamera& fly() { return mFly; }
    PathSession& path() { return mPath; }

    // One frame: the mode keys (C cycles the mode, P plays or pauses the path, K records a
    // key from `current`), then the fly camera's keys and mouse in fly mode. Returns true
    // when a key was recorded.
    bool handleInput(const Camera& current, Settings& settings, float seconds);
    // The camera of fly and path modes (`lens` gives near, far and fov); the orbit camera is
    // the view command's.
    Camera camera(const Camera& lens, const Camera& orbit, double pathSeconds, Settings& settings);

private:
    CameraMode mMode = CameraMode::Orbit;
    FlyCamera mFly;
    PathSession mPath;
};

// The camera hotkeys, for the help overlay and `cliphud view --help`.
const char* cameraHotkeysText();

} // namespace cliphud
