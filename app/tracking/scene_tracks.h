#pragma once
// Tracked objects declared by the scene itself (glTF node extras {"cliphud": {"track": ...}},
// or the built-in road scene), and how any node-following object keeps up with its node.
//
// Ids: the node's name; "node N" for a nameless node; "NAME (node N)" when several tracked
// nodes share a name, so ids stay unique. A node with a mesh is followed by the centre of the
// world-space box around its mesh's bounds (the halfExtent frames that box, which is the mesh's
// bounds transformed: Bounds::transformed); a node without a mesh by its origin, as a point.
// Colour: the track's, else the TrackedObject default.

#include "overlay/tracked_object.h"
#include "render/scene/scene.h"

#include <string>
#include <vector>

namespace cliphud {

// One object per node with a track, in node order, placed by the current world matrices.
std::vector<TrackedObject> sceneTrackedObjects(const Scene& scene);

// Moves `object` to its node (object.node >= 0) with the current world matrices; with
// `extentFromNode`, also sets halfExtent from the node's mesh bounds. Objects whose node
// index is not in the scene are left alone.
void followNode(const Scene& scene, TrackedObject& object, bool extentFromNode);

// The index of the node named `name`; -1 with `error` ("no node named 'x' in the scene", or
// "N nodes are named 'x'") when there is not exactly one.
int findNodeByName(const Scene& scene, const std::string& name, std::string& error);

} // namespace cliphud
