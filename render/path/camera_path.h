#pragma once
// A scripted camera path: keyframes {t, eye, target or orientation, fov, easing}, timed events
// that change settings, loop and playback speed. PathEvaluator turns the keys into a pose at any
// time: centripetal Catmull-Rom through the eyes, squad through the orientations on the
// shortest arc, fov eased like the position, all in double precision.
//
// Contract of PathEvaluator::at(t), for any finite t:
// - before the first key: the first pose; after the last key: the last pose (open paths);
//   a looping path wraps t into [first key, first key + period);
// - keys with the same time are a cut: from that time on the later key wins;
// - keys with the same pose as their neighbour (zero-length segments, duplicated keys) hold
//   still and do not bend the curve around them;
// - a looping path whose last key is not the first key's pose gets a closing segment back to
//   the first key, so position and direction are continuous across the seam.
// Poses are always finite with a unit orientation quaternion.

#include "render/camera.h"
#include "render/path/easing.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cliphud {

struct PathKey {
    double t = 0.0;
    glm::dvec3 eye{0.0};
    // Where the camera looks: a point, or a rotation (the camera looks down its -Z, +Y up).
    // Neither: the direction of the previous key (straight down -Z for the first).
    std::optional<glm::dvec3> target;
    std::optional<glm::dquat> orientation;
    double fovDegrees = 60.0;     // vertical
    Easing ease = Easing::Linear; // of the segment that starts at this key
};

// At path time t, each "key=value" of `set` goes through Settings::assign.
struct PathEvent {
    double t = 0.0;
    std::vector<std::pair<std::string, std::string>> set; // setting key, value text
};

struct CameraPath {
    std::vector<PathKey> keys;     // times non-decreasing
    std::vector<PathEvent> events; // times non-decreasing
    bool loop = false;
    // Looping paths: time from the first key until it comes round again. Unset: the last key's
    // time if it repeats the first pose, else one average segment more.
    std::optional<double> period;
    double speed = 1.0; // path seconds per second of playback
};

struct CameraPose {
    glm::dvec3 eye{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    double fovY = 1.0471975511965976; // radians

    glm::dvec3 forward() const;
    glm::dvec3 up() const;
    // The render camera (float), looking at a point 10 m ahead; near and far from `lens`.
    Camera camera(const Camera& lens = Camera()) const;
};

// The rotation of a camera at `eye` looking at `target` with +Y up (another up when looking
// straight up or down); the identity when the two points coincide.
glm::dquat lookRotation(const glm::dvec3& eye, const glm::dvec3& target);

// A key taken from a render camera, for record mode.
PathKey keyFromCamera(const Camera& camera, double t);

class PathEvaluator {
public:
    // Throws std::invalid_argument for no keys, unsorted or non-finite times.
    explicit PathEvaluator(const CameraPath& path);

    double start() const { return mStart; }
    double end() const { return mEnd; } // looping: start + period
    bool loop() const { return mLoop; }
    // Looping: t wrapped into [start, end); open: t clamped to [start, end].
    double wrap(double t) const;
    CameraPose at(double t) const;

private:
    struct Node {
        double t;
        glm::dvec3 eye;
        glm::dquat q; // hemisphere-consistent with the previous node
        glm::dquat s; // squad control point
        double fovY;
        Easing ease;
    };
    // The index of the nearest node before (step -1) or after (+1) `i` whose eye differs from
    // node i's, wrapping on loops; -1 when there is none.
    int distinctNeighbour(int i, int step) const;

    std::vector<Node> mNodes;
    bool mLoop = false;
    int mCycle = 0; // looping: the number of distinct nodes round the loop
    double mStart = 0.0;
    double mEnd = 0.0;
};

} // namespace cliphud
