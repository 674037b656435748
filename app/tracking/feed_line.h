#pragma once
// One line of the live feed (JSON lines), parsed without side effects so it can be tested and
// fuzzed on its own:
//
//   {"id": "car7", "position": [1.5, 0, -40], "label": "Car 7", "kind": "vehicle"}
//   {"id": "car7", "position": [1.5, 0, -42]}          (partial update)
//   {"id": "car7", "remove": true}
//   {"id": "car7", "t": 12.35, "position": [1.5, 0, -44], "heading": 90, "size": [4.5, 1.6, 1.9]}
//   {"entities": [...], "deletions": [...]}              (a Foxglove SceneUpdate, JSON encoding)
//
// Fields as in track_json.h, plus "t" and "remove"; an object without "id" that has
// "entities" or "deletions" is read as a foxglove.SceneUpdate (foxglove/scene_update.h). Blank
// lines (spaces, tabs, a trailing '\r') are skipped; lines over kMaxFeedLineBytes, invalid JSON, a
// non-object and bad fields are errors.

#include "app/tracking/track_update.h"

#include <string>
#include <string_view>
#include <vector>

namespace cliphud {

constexpr std::size_t kMaxFeedLineBytes = 65536;

struct FeedLine {
    enum class Kind { Update, Blank, Error };
    Kind kind = Kind::Blank;
    std::vector<TrackUpdate> updates; // Kind::Update: one, or a SceneUpdate's entities
    std::string error; // Kind::Error: one line, "position: expected ..." or "not valid JSON: ..."
};

// `maxBytes`: the longest line taken; a Foxglove WebSocket message or a replayed recording of
// one may be a SceneUpdate of up to kMaxSceneUpdateBytes (foxglove/scene_update.h).
FeedLine parseFeedLine(std::string_view line, std::size_t maxBytes = kMaxFeedLineBytes);

} // namespace cliphud
