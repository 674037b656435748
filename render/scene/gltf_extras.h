#pragma once
// Our own data in glTF "extras", under the key "cliphud" (internal to render/scene):
//
//   node:     "extras": {"cliphud": {"track": {"label": "Truck 12", "kind": "vehicle",
//                                              "priority": 2, "colour": [1, 0.5, 0, 1]}}}
//   material: "extras": {"cliphud": {"reflective": true}}
//   light:    "extras": {"cliphud": {"castShadows": true}}   (a KHR_lights_punctual light)
//   scene:    "extras": {"cliphud": {"sky": {"zenith": [0.07, 0.13, 0.34],
//                                            "horizon": [0.6, 0.4, 0.28]},
//                                    "bloom": true}}
//
// The sky's colours are linear RGB, each optional (the built-in sky's where absent): the
// gradient the sky and the environment lighting are made of, in the glTF scene imported. "bloom"
// (true or false) says whether the scene wants bloom, for bloom.enabled=auto.
//
// Every track field is optional: label defaults to the node's name (or "node N" when it has
// none), kind to "vehicle", priority to 0; colour takes 3 or 4 finite numbers (alpha 1 when
// 3). A value of the wrong type is an error naming the node and the field; an unknown key under
// "cliphud" is a warning, so a misspelt field does not vanish silently. Other extras are kept as
// JSON text only.

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <optional>
#include <string>

namespace cliphud::gltf {

// Fills node.extrasJson with `extrasJson` (the node's "extras" as JSON text, may be empty) and
// node.track from its "cliphud" part. node.name must already be set.
void readNodeExtras(ImportContext& ctx, const std::string& extrasJson, std::size_t nodeIndex,
                    Node& node);

// Material::reflective from a material's "extras" JSON text (may be empty).
std::optional<bool> readMaterialReflective(ImportContext& ctx, const std::string& extrasJson,
                                           const std::string& materialLabel);

// Light::castShadows from a KHR_lights_punctual light's "extras" JSON text (may be empty).
std::optional<bool> readLightCastShadows(ImportContext& ctx, const std::string& extrasJson,
                                         const std::string& lightLabel);

// Scene::skyZenith, ::skyHorizon and ::bloom from the imported glTF scene's "extras" JSON text (may
// be empty); `sceneLabel` names that scene in messages.
void readSceneExtras(ImportContext& ctx, const std::string& extrasJson,
                     const std::string& sceneLabel, Scene& scene);

} // namespace cliphud::gltf
