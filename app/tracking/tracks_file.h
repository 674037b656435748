#pragma once
// Tracks files (--tracks FILE.json): tracked objects declared beside the scene.
//
//   {"objects": [
//     {"id": "exit4", "label": "Exit 4", "kind": "waypoint", "position": [1.9, 0, -320],
//      "colour": [0.2, 1, 0.4], "priority": 2},
//     {"id": "car red", "label": "Car 12 (tracked)", "priority": 5}
//   ]}
//
// Each entry has the fields of track_json.h (no "remove"). Entries are applied over the scene's
// own tracks in file order; an id the scene already tracks overrides only the fields given.
// Problems become BadInputError with one line naming the file and the field:
// "tracks.json: objects[3].position: expected an array of 3 finite numbers".

#include "app/tracking/track_update.h"

#include <string>
#include <string_view>
#include <vector>

namespace cliphud {

struct TrackFileEntry {
    TrackUpdate update;
    std::string where; // "tracks.json: objects[3]", the prefix of this entry's error messages
};

// `name` is the file's name as the user gave it. Throws BadInputError.
std::vector<TrackFileEntry> parseTracksFile(std::string_view text, const std::string& name);
// Reads and parses `path` (at most 64 MiB). Throws BadInputError.
std::vector<TrackFileEntry> loadTracksFile(const std::string& path);

} // namespace cliphud
