#pragma once
// The "Path" section of the viewer panel: camera mode, the path timeline (play, pause, scrub,
// speed, loop), record mode (add a key from the current camera, edit key times, delete keys),
// the path's events, and loading and saving the path file. Plain ImGui calls; it appends to the
// panel window ("cliphud"). Its keys are rows of the hotkey table, which also writes their help.

#include "app/viewer/camera_controls.h"
#include "render/scene/scene.h"
#include "render/settings.h"

#include <string>

namespace cliphud {

struct PathPanelState {
    char file[512] = "path.json";
    std::string status;
    bool statusIsError = false;
};

// `current` is the camera shown this frame (what "add key" records).
void drawPathPanel(PathPanelState& state, CameraControls& controls, const Scene& scene,
                   Settings& settings, const Camera& current);

} // namespace cliphud
