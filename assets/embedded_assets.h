#pragma once
// Files under assets/ that the binary carries (assets/CMakeLists.txt lists them; embed.cmake
// writes their bytes into the build at build time), found by their path under assets/, e.g.
// "scenes/wet_road.gltf". Read-only, alive for the whole program.

#include <cstddef>
#include <string_view>

namespace cliphud {

struct EmbeddedAsset {
    const char* path; // under assets/, with '/'
    const unsigned char* data;
    std::size_t size;
};

const EmbeddedAsset* embeddedAssetsBegin();
const EmbeddedAsset* embeddedAssetsEnd();

// The asset at `path`, or nullptr when the binary does not carry it.
const EmbeddedAsset* findEmbeddedAsset(std::string_view path);

} // namespace cliphud
