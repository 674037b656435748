#pragma once
// The built-in drive through the built-in road scene (assets/scenes/wet_road.gltf), a 20 s
// loop in step with its traffic: from the driver's seat down the right lane, past the oncoming
// car, out round the creeping van and back, then up and back over the road (tracked cars
// ahead, the hazard cone behind the start below) and down into the seat again.
// assets/paths/default_drive.json is this path saved (a test keeps the two the same).

#include "render/path/camera_path.h"

namespace cliphud {

CameraPath defaultDrivePath();

} // namespace cliphud
