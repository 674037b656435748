#pragma once
// One scene's node hierarchy to Scene::nodes (internal to render/scene): the one chosen
// (GltfSource::scene), else the file's default scene, else scene 0. Asking for a scene the file
// does not have is NoSuchSceneError, naming the file and how many it has.
//
// Nodes are flattened parents first (depth first, children in file order), so one forward
// sweep resolves world matrices. A cycle, a child shared by two parents or a missing node is an
// error. Nodes outside that scene are not imported, but for the levels of detail its nodes'
// MSFT_lod names (gltf_lod.h). Each node's TRS (or matrix) must be
// finite; its mesh, camera, skin and KHR_lights_punctual light must exist, and the first node
// placing a camera or light becomes that CameraInfo's or Light's node. Extras are read as
// gltf_extras.h says, EXT_mesh_gpu_instancing as gltf_instancing.h says. Skins and morph weights
// are checked once the meshes are in (gltf_skin.h, gltf_morph.h).

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <tiny_gltf.h>

#include <vector>

namespace cliphud::gltf {

// Fills scene.nodes (scene.cameras and scene.lights must already be filled) from glTF scene
// `sceneIndex` (-1: the default) and returns, for each glTF node, its index in scene.nodes, or
// -1 when it is not part of that scene.
std::vector<int> importNodes(ImportContext& ctx, const tinygltf::Model& model, int sceneIndex,
                             Scene& scene);

// Fills scene.fileScenes (name and node count of each), fileScene (the one `chosen`, -1 the
// default) and defaultFileScene.
void listScenes(const tinygltf::Model& model, int chosen, Scene& scene);

} // namespace cliphud::gltf
