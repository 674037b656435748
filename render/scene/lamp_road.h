#pragma once
// A street at night made in code, for `cliphud bench lights` and the light-culling tests: a
// long straight road (a plane) between two facades, lamps on poles along both sides (spot lights
// pointing down on the left, point lights on the right, every one with a KHR_lights_punctual
// range), and a dim sun. The lamps are kLampSpacing apart on each side, so the road grows with
// their number (4,096 lamps: 24.6 km) and a view along it sees the nearest few dozen, as on a real
// street. The poles are one instanced mesh (EXT_mesh_gpu_instancing), so the draw count does not
// grow with the lamps.

#include "render/camera.h"
#include "render/scene/scene.h"

namespace cliphud {

constexpr float kLampSpacing = 12.0f; // metres between lamps on one side
constexpr float kLampHeight = 7.0f;
constexpr float kLampRange = 24.0f;

Scene lampRoadScene(int lamps);

// Frame `frame` of a drive along it: in the right lane at 1.5 m, 0.4 m further each frame,
// looking down the road.
Camera lampRoadCamera(int frame);

} // namespace cliphud
