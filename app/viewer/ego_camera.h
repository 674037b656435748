#pragma once
// The camera that rides the host vehicle (`--camera ego` in view and render): at the driver's
// eye, looking along the vehicle's forward, its up the vehicle's up, so it pitches and rolls
// with the body.
//
// The eye is kEgoEyeHeight above the bottom of the vehicle's box, on its centre line and at
// its centre lengthwise (halfway between a driver's seat and the front of a car is within the
// box anyway, and the ego has no marker that could frame it). A vehicle without a size is a
// point at its centre: the eye is kEgoEyeHeight above that point. Forward is the object's
// own -Z (orientation * (0, 0, -1), as for every tracked object); the lens (field of view,
// near and far planes) is the one the command would use otherwise.

#include "overlay/tracked_object.h"
#include "render/camera.h"

namespace cliphud {

constexpr float kEgoEyeHeight = 1.2f; // metres above the bottom of the box

Camera egoCamera(const TrackedObject& ego, const Camera& lens);

} // namespace cliphud
