#pragma once

// One object the HUD follows: what it is, how to show it, and where it is this frame.
//
// Contract: plain data, filled by its source (glTF node extras, a tracks file, the live feed)
// and, for node-following objects, moved every frame by the app from the node's world matrix.
// `id` is unique among the tracked objects of a run; sources that update or remove an object
// (the live feed) address it by id. Positions are world space in metres; a zero halfExtent
// means a point marker, otherwise the marker frames the projected box: position +/- halfExtent
// along the object's own axes, turned by `orientation` (identity: axis-aligned). Ordering when
// markers compete for space: higher priority first, then the nearer object, then id (so the order
// is deterministic).

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <string>

namespace cliphud {

struct TrackedObject {
    std::string id;
    std::string label;
    std::string kind = "vehicle"; // vehicle, waypoint, hazard, pedestrian, ...
    int priority = 0;
    glm::vec4 colour{1.0f, 1.0f, 1.0f, 1.0f}; // linear RGBA
    glm::vec3 position{0.0f};
    glm::vec3 halfExtent{0.0f};
    int node = -1; // scene node it follows (index into Scene::nodes), -1 when free
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f}; // object to world; w first (GLM order)
    glm::vec3 velocity{0.0f};                      // metres per second, world
    bool stale = false; // a feed object not updated for tracking.staleAfter seconds
};

} // namespace cliphud
