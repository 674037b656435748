#pragma once
// glTF samplers and metallic-roughness materials (internal to render/scene).
//
// A material's five textures resolve through glTF's texture objects straight to Scene::images
// and Scene::samplers (glTF image i is Scene image i, sampler j is Scene sampler j), with their
// texCoord set and KHR_texture_transform (offset, rotation, scale, and the texCoord override).
// KHR_materials_emissive_strength, alpha modes, double-sidedness and our extras
// {"cliphud": {"reflective": bool}} are read too; KHR_materials_transmission and _volume by
// gltf_transmission.h, with the extension helpers below. Factors must be finite; those that glTF
// bounds to [0, 1] are clamped there with a warning. Only TEXCOORD_0 and TEXCOORD_1 exist in
// Vertex, so a texture on any other set is an error.
//
// A texture whose image is in a format we cannot decode (KHR_texture_basisu, EXT_texture_webp,
// ...) uses its PNG/JPEG `source` when it has one; without one it is a warning and the material
// is drawn as if it had no such texture. Images that then fail to decode (gltf_image.h) are
// dropped from the materials the same way.

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace cliphud::gltf {

std::vector<SamplerInfo> importSamplers(const ImportContext& ctx, const tinygltf::Model& model);

std::vector<Material> importMaterials(ImportContext& ctx, const tinygltf::Model& model);

// Every texture of a material: the five core ones and the material extensions' (for the sweeps
// that visit each).
std::vector<TextureRef*> materialTextures(Material& m);
std::vector<const TextureRef*> materialTextures(const Material& m);

// The pieces the material extensions' decoder (gltf_material_extensions.h) shares.
// A number member of a tinygltf object value; false when absent, fails when not a finite number.
bool numberMember(const ImportContext& ctx, const tinygltf::Value& object, const char* key,
                  const std::string& where, double& out);
// Texture `index` (-1: none) on set `texCoord`, with the KHR_texture_transform in `extensions`;
// `where` names the texture's place in messages ("material 0 'paint' clearcoatTexture").
TextureRef textureRef(ImportContext& ctx, const tinygltf::Model& model, int index, int texCoord,
                      const tinygltf::ExtensionMap& extensions, const std::string& where);
// A factor glTF bounds to [0, 1]: fails when not finite, clamped with a warning outside.
float clampedFactor(ImportContext& ctx, double value, const std::string& where, const char* name);

// Members of a material extension's object, for the extensions' own decoders: a factor glTF
// bounds to [0, 1] (clamped with a warning, `otherwise` when absent); a textureInfo {index,
// texCoord, extensions} (none when absent).
float extensionFactor(ImportContext& ctx, const tinygltf::Value& object, const char* key,
                      const std::string& where, float otherwise);
TextureRef extensionTexture(ImportContext& ctx, const tinygltf::Model& model,
                            const tinygltf::Value& object, const char* key,
                            const std::string& where);

// Which images some material's texture reads (so only those are decoded).
std::vector<bool> imagesUsed(const std::vector<Material>& materials, std::size_t imageCount);

// Clears every texture reference whose image has no pixels (it was given up with a warning).
void dropTexturesWithoutPixels(std::vector<Material>& materials,
                               const std::vector<ImageData>& images);

} // namespace cliphud::gltf
