#pragma once
// glTF 2.0 (.gltf with external or embedded buffers, .glb) to Scene, through tinygltf and then
// our own validation. The importer never opens files itself: app/ hands it the bytes and a
// reader for the external resources, so the same code runs on fuzzed bytes.
//
// Every problem is reported as SceneError whose message is one line "NAME: problem". Problems
// that do not stop the import (ignored features: unknown extensions, a third set of joints and
// weights; repaired data: skin weights that do not sum to 1; textures whose image cannot be read
// or decoded, which are then left out of their materials) go to logWarning, once per kind and
// file; GltfSource::strict makes any of them fail the import.
//
// What is read, and where each rule lives: meshes and attributes (gltf_mesh.h), materials,
// textures and samplers (gltf_material.h), images (gltf_image.h), nodes, cameras and lights
// (gltf_node.h, gltf_camera.h, gltf_light.h), skins (gltf_skin.h), morph targets
// (gltf_morph.h), animations (gltf_animation.h), our extras
// (gltf_extras.h), the .glb container (gltf_glb.h). Every accessor is checked against the
// bytes really present before anything is allocated for it (gltf_accessor.h), and the total
// decoded size is capped relative to the file's size, so a small file cannot ask for gigabytes.
//
// Index mapping: Scene::images, ::samplers, ::materials, ::meshes, ::cameras and ::lights keep
// the glTF order and indices; Scene::nodes holds only the chosen (else the default) scene's
// nodes, parents first, and every node reference (CameraInfo::node, Light::node,
// AnimationChannel::node, Skin::joints, Skin::skeleton) is a Scene::nodes index; Node::skin
// keeps the glTF skin index.

#include "render/scene/scene.h"

#include <functional>
#include "render/printable.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace cliphud {

// A scene that cannot be loaded; one line naming the file (control bytes escaped here).
class SceneError : public std::runtime_error {
public:
    explicit SceneError(const std::string& message)
        : std::runtime_error(escapeControlBytes(message)) {}
};

// The scene a GltfSource asks for (GltfSource::scene) does not exist in the file; the message
// names the file and how many scenes it has. A wrong choice rather than a broken file.
class NoSuchSceneError : public SceneError {
public:
    using SceneError::SceneError;
};

// Reads the resource at `uri` (already resolved against the scene's folder) into `bytes`;
// returns false with `error` set when it cannot.
using ResourceReader = std::function<bool(const std::string& uri, std::vector<unsigned char>& bytes,
                                          std::string& error)>;

struct GltfSource {
    std::string displayName;          // used in every error message, usually the path
    std::string baseDir;              // folder that relative URIs resolve against
    std::vector<unsigned char> bytes; // the .gltf text or the .glb container
    ResourceReader readResource;      // may be empty: then external URIs are errors
    int scene = -1;                   // the glTF scene to import; -1: the file's default
    // Every warning fails the import (after all of them are logged): `--strict`.
    bool strict = false;
    // Extensions the file uses that this build ignores are a debug note instead of a warning:
    // for cliphud's own scenes (road_scenes.h), whose user did not choose the file and cannot
    // act on it. Opening the same file by name still warns.
    bool quietIgnoredExtensions = false;
};

Scene importGltf(const GltfSource& source);

} // namespace cliphud
