#pragma once
// Reads one tracked object's JSON object (a tracks-file entry or a feed line) into a
// TrackUpdate. Shared by both so the two formats cannot drift apart; internal to app/tracking.
//
// Fields: id (non-empty string, required), label (string), kind (non-empty string), priority
// (integer), colour ([r, g, b] or [r, g, b, a], finite), position ([x, y, z], finite),
// halfExtent ([x, y, z], finite, >= 0) or size (the full extent, twice the halfExtent), node
// (non-empty string, not with position), orientation ([x, y, z, w] quaternion, normalised) or
// heading/pitch/roll (degrees, see orientationFromHeadingPitchRoll), velocity ([x, y, z] m/s);
// with allowRemove (a feed line) also t (seconds on the sender's clock) and remove (true: no
// other field but id). Any other key is an error, so a
// misspelt field is reported instead of silently ignored.

#include "app/tracking/track_update.h"

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json_fwd.hpp>

#include <string>

namespace cliphud {

// Fills `out` from `object`, which callers have checked is a JSON object. Returns "" or one
// line "field: problem" ("position: expected an array of 3 finite numbers"), naming the first
// bad field in a fixed order.
std::string readTrackUpdate(const nlohmann::json& object, bool allowRemove, TrackUpdate& out);

// The scene-axis rotation of a feed's heading, pitch and roll in degrees: heading turns about
// +Y (up; positive turns -Z, the scene's forward, toward -X, i.e. to the left), then pitch
// about the turned +X (positive raises the nose), then roll about the turned Z.
glm::quat orientationFromHeadingPitchRoll(float headingDeg, float pitchDeg, float rollDeg);

} // namespace cliphud
