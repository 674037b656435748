#pragma once
// The registry of tracked objects: what the scene declares, what a tracks file adds or
// overrides, and what the live feed creates, changes and removes, addressed by id. The frame
// loop calls frame() once per frame, after animation, and hands the result to the HUD.
//
// Not thread-safe: the feed's reader thread never touches it; the frame loop drains the feed's
// queue into apply() (see tracking_sources.h). Removing an object may reorder the rest (the HUD
// orders markers by priority, distance and id, never by position in this list).

#include "app/tracking/track_update.h"
#include "app/tracking/tracks_file.h"
#include "overlay/tracked_object.h"
#include "render/scene/scene.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace cliphud {

class TrackedObjects {
public:
    // Drops every object, then adds the scene's tracks and applies the file entries over them.
    // Returns one line per entry that could not be applied ("tracks.json: objects[2].node: no
    // node named 'truck' in the scene"); the other entries still apply.
    std::vector<std::string> reset(const Scene& scene, const std::vector<TrackFileEntry>& file);

    // Creates, changes or removes one object. Returns "" or "field: problem" (an unknown node,
    // a new object with neither position nor node). Removing an unknown id is not an error:
    // a feed may repeat its removals.
    std::string apply(const Scene& scene, const TrackUpdate& update);

    // Moves node-following objects to their nodes' current world bounds; the objects.
    const std::vector<TrackedObject>& frame(const Scene& scene);

    const std::vector<TrackedObject>& objects() const { return mObjects; }
    // nullptr when there is no object with this id.
    const TrackedObject* find(const std::string& id) const;

    // The host vehicle: the object the latest update marked ego (OSI's host_vehicle_id), for
    // `--camera ego`; nullptr when there is none (yet, or it was removed).
    // Stopgap of the OSI work (keepPose below) until the timed registry samples poses.
    const TrackedObject* ego() const { return mEgoId.empty() ? nullptr : find(mEgoId); }

private:
    // Keeps what the untimed registry does not: the ego mark, orientation and velocity.
    void keepPose(const TrackUpdate& update, TrackedObject& object);
    std::string mEgoId;

    std::vector<TrackedObject> mObjects;
    std::vector<char> mExtentFromNode; // parallel to mObjects
    std::unordered_map<std::string, std::size_t> mIndex;
};

} // namespace cliphud
