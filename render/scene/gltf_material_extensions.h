#pragma once
// The material extensions that change shading (internal to render/scene): KHR_materials_unlit,
// KHR_materials_clearcoat, KHR_materials_specular, KHR_materials_sheen and
// KHR_materials_pbrSpecularGlossiness, read from a glTF material into Material's structs
// (scene.h). An extension that is absent leaves its struct at the defaults that switch it off.
//
// Each extension must be a JSON object; its factors must be finite numbers of the right shape
// (one line naming the material, the extension and the member otherwise); factors glTF bounds
// to [0, 1] are clamped there with a warning, specularColorFactor (allowed above 1) only at 0.
// Their textures resolve as the core ones do (gltf_material.h): KHR_texture_transform, texCoord,
// a missing texture or image is an error, an undecodable one a warning.
//
// KHR_materials_pbrSpecularGlossiness replaces the metallic-roughness parameters: its diffuse
// goes to baseColor and baseColorTexture, metallic becomes 0 and roughness 1 - glossiness (so
// the reflection plan sees the material as it is drawn).

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <tiny_gltf.h>

#include <string>

namespace cliphud::gltf {

void readMaterialExtensions(ImportContext& ctx, const tinygltf::Model& model,
                            const tinygltf::Material& source, const std::string& where,
                            Material& mat);

} // namespace cliphud::gltf
