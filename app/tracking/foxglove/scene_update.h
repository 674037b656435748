#pragma once
// A foxglove.SceneUpdate message in its JSON encoding (the schema of foxglove/schemas,
// jsonschema/SceneUpdate.json), read into tracked-object updates. Internal to app/tracking; fed
// by feed lines (feed_line.h) and by the Foxglove WebSocket client (foxglove_client.h).
//
// Each entity becomes one object, id "fox:<entity id>" (the prefix keeps Foxglove ids apart
// from a tracks file's and from OSI's "osi:<id>", and names the objects an ALL deletion would
// clear). What places it is its first primitive in this order: a cube, sphere or cylinder (its
// pose is the box's centre and turn, its size the full extent), an arrow (a box around shaft
// and head, centred halfway along it), a model, a text (a point at their pose). Texts come last
// because a label usually floats above what it names. An entity with none of these (only lines
// or triangles) is skipped. The label is the first text's `text`, else metadata "label" or
// "name"; metadata "kind" is the kind; the colour is the placing primitive's {r, g, b, a} (a
// colour without `a` is opaque). `timestamp` {sec, nsec} is the update's time (a zero stamp, as
// many senders leave it, is no time); a `lifetime` above zero is TrackUpdate::lifetime.
// `frame_id` is not resolved (there is no transform tree): poses are taken as world poses.
//
// Deletions come first in the output, as Foxglove applies them before the entities: type 0
// (MATCHING_ID) removes "fox:<id>". Type 1 (ALL) removes nothing yet: the registry has no
// "every object whose id starts with fox:" update (see the report on issue 17); the deletion's
// timestamp ("only entities older than this") is not applied: a removal is immediate.
//
// Axes: Foxglove and ROS have x forward, y left, z up; the scene is glTF (x right, y up, z
// backward). kFoxgloveToScene maps them (x forward -> -Z, y left -> -X, z up -> +Y), the same
// default as OSI's; positions map by it, orientations are conjugated by it, and a box's half
// extent is |toScene| applied to half its size, so a car 4.5 m long along Foxglove's x is
// 4.5 m long along the scene's z.
//
// Bad input is refused whole with one line naming the first bad field; fields we do not read
// (lines, triangles, a text's font size, ...) are not checked beyond their JSON type, so a
// newer schema with more fields still reads. At most kMaxSceneEntities entities and
// kMaxSceneDeletions deletions per message, kMaxScenePrimitives primitives of a kind per entity.

#include "app/tracking/track_update.h"

#include <glm/mat3x3.hpp>
#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cliphud {

constexpr std::size_t kMaxSceneEntities = 10000;
constexpr std::size_t kMaxSceneDeletions = 10000;
constexpr std::size_t kMaxScenePrimitives = 10000;
// A whole SceneUpdate's JSON text, for readers that are not bound by kMaxFeedLineBytes (the
// WebSocket client): 10,000 entities of about 400 bytes each fit.
constexpr std::size_t kMaxSceneUpdateBytes = std::size_t(16) << 20;

constexpr const char* kFoxgloveIdPrefix = "fox:";

// Columns: the scene vectors of Foxglove's x, y and z.
inline const glm::mat3 kFoxgloveToScene{glm::vec3(0, 0, -1), glm::vec3(-1, 0, 0),
                                        glm::vec3(0, 1, 0)};

// Appends to `out` (nothing when the message is bad). Returns "" or one line naming the first
// bad field ("entities[3].cubes[0].size: expected {x, y, z} of finite numbers >= 0").
std::string readSceneUpdate(const nlohmann::json& message, std::vector<TrackUpdate>& out,
                            const glm::mat3& toScene = kFoxgloveToScene);

// The same from JSON text of at most kMaxSceneUpdateBytes; errors also for text that is not
// JSON or not an object.
std::string readSceneUpdateText(std::string_view text, std::vector<TrackUpdate>& out,
                                const glm::mat3& toScene = kFoxgloveToScene);

} // namespace cliphud
