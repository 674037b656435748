#pragma once
// glTF 2.0 (.gltf with external or embedded buffers, .glb) to Scene, through tinygltf and then
// our own validation. The importer never opens files itself: app/ hands it the bytes and a
// reader for the external resources, so the same code runs on fuzzed bytes.
//
// Every problem is reported as SceneError whose message is one line "NAME: problem".

#include "render/scene/scene.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cliphud {

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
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
};

Scene importGltf(const GltfSource& source);

} // namespace cliphud
