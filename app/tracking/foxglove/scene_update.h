#pragma once
// A foxglove.SceneUpdate message in its JSON encoding, read into tracked-object updates:
// each entity becomes one object (id = entity id), its first cube the object's box, its pose
// the object's position and orientation, its first text the label; `deletions` remove objects.
// Internal to app/tracking; fed by feed lines and the Foxglove WebSocket client.

#include "app/tracking/track_update.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace cliphud {

// Appends to `out`. Returns "" or one line naming the first bad field
// ("entities[3].cubes[0].size: expected {x, y, z} of finite numbers >= 0").
std::string readSceneUpdate(const nlohmann::json& message, std::vector<TrackUpdate>& out);

} // namespace cliphud
