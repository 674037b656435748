#pragma once
// KHR_materials_transmission and KHR_materials_volume of one glTF material (internal to
// render/scene): transmissionFactor [0, 1] and transmissionTexture (R); thicknessFactor (>= 0,
// mesh units), thicknessTexture (G), attenuationDistance (> 0, default infinite) and
// attenuationColor (each channel [0, 1]). Factors out of range are clamped with a warning; a
// negative thickness, a distance that is not positive, or a member of the wrong kind is an
// error naming the material.

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <tiny_gltf.h>

#include <string>

namespace cliphud::gltf {

// `where` names the material ("material 2 'glass'").
Transmission importTransmission(ImportContext& ctx, const tinygltf::Model& model,
                                const tinygltf::Material& material, const std::string& where);

} // namespace cliphud::gltf
