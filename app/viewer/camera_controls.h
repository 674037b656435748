#pragma once
// The viewer's camera modes: orbit (the mouse, handled by the view command), fly (held keys +
// mouse drag) and path playback (the PathSession's pose and events). The fly camera reads held
// keys and the mouse as ImGui state and leaves them to ImGui when it wants them; the one-shot
// keys that switch modes, play the path and record are rows of the hotkey table (hotkeys.h).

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

    // One frame of the fly camera's held keys and mouse drag, in fly mode.
    void handleInput(float seconds);
    // The camera of fly and path modes (`lens` gives near, far and fov); the orbit camera is
    // the view command's.
    Camera camera(const Camera& lens, const Camera& orbit, double pathSeconds, Settings& settings);

private:
    CameraMode mMode = CameraMode::Orbit;
    FlyCamera mFly;
    PathSession mPath;
};

} // namespace cliphud
