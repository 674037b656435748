#pragma once
// PNG output that never leaves a half-written file looking complete: the picture is encoded in
// memory, written to "NAME.partial", flushed, then renamed over NAME.

#include "render/image.h"

#include <filesystem>

namespace cliphud {

// Throws OutputError naming the path on any failure (disk full, no permission).
void writePng(const std::filesystem::path& path, const Image& image);

// Reads a PNG as RGBA8; throws BadInputError naming the path when it cannot.
Image readPng(const std::filesystem::path& path);

} // namespace cliphud
