#pragma once
// Small glTF documents written by tests: a valid one-triangle scene, and helpers to break it in
// one specific way at a time.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace cliphud::test {

std::string base64(const std::vector<unsigned char>& bytes);

// One indexed triangle (positions + unsigned short indices) in a data: URI buffer, one node,
// one material, one camera node. Tests edit the JSON and dump it.
nlohmann::json triangleGltf();

// The same triangle as a .glb container (JSON chunk + BIN chunk).
std::vector<unsigned char> triangleGlb();

} // namespace cliphud::test
