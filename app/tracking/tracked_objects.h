#pragma once
// The registry of tracked objects: what the scene declares, what a tracks file adds or
// overrides, and what the live feed creates, changes and removes, addressed by id. The frame
// loop calls frame() once per frame, after animation, and hands the result to the HUD.
//
// Not thread-safe: the feed's reader thread never touches it; the frame loop drains the feed's
// queue into apply() (see tracking_sources.h). Removing an object may reorder the rest (the HUD
// orders markers by priority, distance and id, never by position in this list).
//
// Timed updates (TrackUpdate::time) with a position are motion samples (overlay/motion_track.h):
// frame() shows each timed object at the sender time it is given, interpolated or continued.
// When a sample arrives for a time the object was already being continued past, the pose
// would jump to the corrected path: the difference is kept as an offset that fades over
// kCorrectionSeconds, so the marker glides onto the new path instead. An untimed position
// drops the object's samples and places it at once, as a scene or tracks-file object is.
// A timed object not updated for staleAfter seconds (feed clock) is stale, and removed after
// removeAfter. An object given a lifetime is removed that long after the update that gave it,
// timed or not. The host vehicle (TrackUpdate::ego) is tracked the same way but kept apart
// from the objects: it gets no marker; ego() gives its pose.

#include "app/tracking/track_update.h"
#include "app/tracking/tracks_file.h"
#include "overlay/motion_track.h"
#include "overlay/tracked_object.h"
#include "overlay/tracking_options.h"
#include "render/scene/scene.h"

#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

namespace cliphud {

inline constexpr double kCorrectionSeconds = 0.25; // time constant of the correction's fade

// What one frame samples timed objects with.
struct TrackingFrame {
    double now = 0.0;        // the feed clock (arrivals are on it)
    double senderTime = 0.0; // the sender's time shown: now - clock offset - tracking.delay
    TrackingOptions options;
};

class TrackedObjects {
public:
    // Drops every object, then adds the scene's tracks and applies the file entries over them.
    // Returns one line per entry that could not be applied ("tracks.json: objects[2].node: no
    // node named 'truck' in the scene"); the other entries still apply.
    std::vector<std::string> reset(const Scene& scene, const std::vector<TrackFileEntry>& file);

    // Creates, changes or removes one object. Returns "" or "field: problem" (an unknown node,
    // a new object with neither position nor node). Removing an unknown id is not an error:
    // a feed may repeat its removals.
    // `arrival`: when it arrived, on the feed clock (staleness of timed objects).
    std::string apply(const Scene& scene, const TrackUpdate& update, double arrival = 0.0);

    // Moves node-following objects to their nodes' current world bounds and timed objects to
    // their pose at frame.senderTime; marks and removes the stale ones. The objects.
    const std::vector<TrackedObject>& frame(const Scene& scene, const TrackingFrame& frame);
    const std::vector<TrackedObject>& frame(const Scene& scene) { return this->frame(scene, {}); }
    // Forgets every motion sample (the sender's clock restarted): objects stay where they are
    // shown until new samples come.
    void clearMotion();

    const std::vector<TrackedObject>& objects() const { return mObjects; }
    // nullptr when there is no object with this id.
    const TrackedObject* find(const std::string& id) const;
    // The host vehicle at the last frame(); nullptr when no update marked one.
    const TrackedObject* ego() const { return mHasEgo ? &mEgo : nullptr; }

private:
    struct Motion {
        MotionTrack track;
        glm::vec3 correction{0.0f};
        double lastArrival = 0.0;
        double expiresAt = INFINITY; // feed clock: a lifetime's end
        bool timed = false;
    };
    void addSample(TrackedObject& o, Motion& m, const TrackUpdate& u, double arrival);
    void place(TrackedObject& o, Motion& m, const TrackingFrame& frame, double dt);
    void removeAt(std::size_t i);

    std::vector<TrackedObject> mObjects;
    std::vector<char> mExtentFromNode; // parallel to mObjects
    std::vector<Motion> mMotion;       // parallel to mObjects
    std::unordered_map<std::string, std::size_t> mIndex;
    TrackedObject mEgo;
    Motion mEgoMotion;
    bool mHasEgo = false;
    double mLastSenderTime = 0.0;
    double mLastMaxExtrapolation = 0.0;
    bool mFramed = false; // frame() has run with timed objects since the last clearMotion()
};

} // namespace cliphud
