#pragma once
// Per-segment easing of a camera path: maps the segment's local time u in [0, 1] to the spline
// parameter, so a segment can start or stop gently. Every curve is monotonic, maps 0 to 0 and 1
// to 1, and clamps u outside [0, 1], so easing never moves the camera backwards or off the
// segment.

#include <optional>
#include <string>

namespace cliphud {

enum class Easing { Linear, EaseIn, EaseOut, EaseInOut, Hold };

double ease(Easing easing, double u);

// "linear", "ease-in", "ease-out", "ease-in-out", "hold" (stay at the segment's start pose
// until the next key); empty when `name` is none of these.
std::optional<Easing> easingFromName(const std::string& name);
const char* easingName(Easing easing);
// The accepted names, for error messages: "linear, ease-in, ...".
const char* easingNames();

} // namespace cliphud
