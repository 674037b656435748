#pragma once
// Scenes from disk (or the built-in wet road), for every subcommand. Problems with the file
// become BadInputError with a one-line message that starts with the path.

#include "render/scene/scene.h"

#include <optional>
#include <string>

namespace cliphud {

// What to load of a file: GltfSource::scene and ::strict.
struct SceneLoadOptions {
    int scene = -1;      // the glTF scene; -1: the file's default
    bool strict = false; // any warning refuses the file (BadInputError)
};

// No path: the built-in wet road (assets/scenes/wet_road.gltf, embedded). A scene index the file
// does not have is a UsageError (the choice is wrong, not the file) naming the file and how many it
// has.
Scene loadScene(const std::optional<std::string>& path, const SceneLoadOptions& options = {});

} // namespace cliphud
