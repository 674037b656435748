#pragma once
// One change to one tracked object, addressed by id: what a tracks-file entry and a live-feed
// line both parse into. Only the fields that were given are set; the registry
// (tracked_objects.h) lays them over the object's current state, or creates the object.
//
// Rules the registry applies: a position frees the object from its node; a node makes it
// follow that node (position from the node's world bounds every frame, halfExtent too unless
// one is given); `remove` drops the object and carries nothing else.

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
    std::optional<std::string> node; // name of the scene node to follow
};

} // namespace cliphud
