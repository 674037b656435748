#pragma once
// Scenes from disk (or the built-in default), for every subcommand. Problems with the file
// become BadInputError with a one-line message that starts with the path.

#include "render/scene/scene.h"

#include <optional>
#include <string>

namespace cliphud {

// No path: the built-in default road scene.
Scene loadScene(const std::optional<std::string>& path);

} // namespace cliphud
