#pragma once
// MSFT_lod on nodes to Scene::lodGroups (internal to render/scene).
//
// A node's MSFT_lod `ids` name the nodes of its coarser levels, each coarser than the one
// before; its extras' MSFT_screencoverage hold the screen coverage down to which each level is
// drawn. importNodes (gltf_node.h) imports the level nodes, with their children, under the
// finest level's parent: files keep them outside every scene. Another viewer without the
// extension draws the finest level alone, so a malformed use falls back to that with a warning
// naming the node: `ids` that are not node indices, a level (or a node below it) that is also
// in the scene or in another object's levels, a node reached twice through the levels, levels
// nested inside a level, coverage values that are not non-increasing numbers in [0, 1] or not
// one per level (or one fewer), levels with instances that do not match the finest's. A coarser
// level stands in for geometry only: lights, cameras and tracked-object extras on its nodes are
// ignored (the object's are the finest level's). MSFT_lod on materials is not read: each level
// draws its own materials.

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace cliphud::gltf {

struct LodLinks {
    std::vector<int> ids;        // glTF nodes of the coarser levels; empty: no usable extension
    std::vector<float> coverage; // empty: no usable hint
};

// The node's MSFT_lod levels and thresholds, checked on their own (indices into model.nodes).
LodLinks readLodLinks(ImportContext& ctx, const tinygltf::Model& model, const tinygltf::Node& node,
                      const std::string& where);

// Once nodes are in: a level node without instances of its own takes the finest level's
// EXT_mesh_gpu_instancing matrices (from the decode budget), so each instance picks its own
// level; levels with other instance counts, or whose instance i mirrors where the finest's does
// not, leave the object at its finest level, with a warning.
void finishLodGroups(ImportContext& ctx, Scene& scene);

} // namespace cliphud::gltf
