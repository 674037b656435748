#pragma once
// KHR_lights_punctual (internal to render/scene): the file's lights to Scene::lights in order,
// and which light a node places. Type directional, point or spot; colour three finite numbers
// >= 0; intensity finite >= 0; range absent (0, infinite) or > 0; spot cones
// 0 <= inner < outer <= pi/2. Light::node is left for the node pass to fill.

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <tiny_gltf.h>

namespace cliphud::gltf {

Light importLight(const ImportContext& ctx, const tinygltf::Light& light, std::size_t index);

// The light index in the node's KHR_lights_punctual extension, -1 when it has none; a light that
// does not exist is an error naming the node.
int nodeLight(const ImportContext& ctx, const tinygltf::Model& model, const tinygltf::Node& node,
              std::size_t nodeIndex);

} // namespace cliphud::gltf
