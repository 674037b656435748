#pragma once
// One change to one tracked object, addressed by id: what a tracks-file entry and a live-feed
// line both parse into. Only the fields that were given are set; the registry
// (tracked_objects.h) lays them over the object's current state, or creates the object.
//
// Rules the registry applies: a position frees the object from its node; a node makes it
// follow that node (position from the node's world bounds every frame, halfExtent too unless
// one is given); `remove` drops the object and carries nothing else.
//
// Time: `time` is the sender's clock in seconds ("t" in a feed line, an OSI timestamp, a
// Foxglove header stamp). Timed updates are kept as motion samples and the object is shown as
// it was at (now - tracking.delay), interpolated between samples (see tracked_objects.h);
// untimed ones replace the object's state at once. `ego` marks the host vehicle (OSI's
// host_vehicle_id): kept like any object but never given a marker; `--camera ego` rides it.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <string>

namespace cliphud {

struct TrackUpdate {
    std::string id;
    bool remove = false;
    std::optional<std::string> label;
    std::optional<std::string> kind;
    std::optional<int> priority;
    std::optional<glm::vec4> colour;
    std::optional<glm::vec3> position;
    std::optional<glm::vec3> halfExtent;
    std::optional<std::string> node;      // name of the scene node to follow
    std::optional<double> time;           // seconds on the sender's clock
    std::optional<glm::quat> orientation; // unit quaternion, object to world (scene axes)
    std::optional<glm::vec3> velocity;    // metres per second, world (scene axes)
    // Seconds after its arrival that the object is removed unless a later update gives it a
    // new lifetime (an update without one keeps the expiry it had).
    std::optional<double> lifetime;
    bool ego = false;
    // With remove: drops every object whose id starts with `id` (a Foxglove ALL deletion
    // clears "fox:"), not only the one with that id.
    bool removeAll = false;
};

} // namespace cliphud
