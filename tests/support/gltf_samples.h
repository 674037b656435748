#pragma once
// Small glTF documents written by tests: a valid one-triangle scene, helpers to break it in
// one specific way at a time, and a builder for documents with textures, lights, animations.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cliphud::test {

std::string base64(const std::vector<unsigned char>& bytes);
std::string dataUri(const std::string& mimeType, const std::vector<unsigned char>& bytes);

// One indexed triangle (positions + unsigned short indices) in a data: URI buffer, one node,
// one material, one camera node. Tests edit the JSON and dump it.
nlohmann::json triangleGltf();

// The same triangle as a .glb container (JSON chunk + BIN chunk).
std::vector<unsigned char> triangleGlb();

// A .glb container around `json` and `bin` (both padded to 4 bytes; an empty bin omits the
// BIN chunk).
std::vector<unsigned char> makeGlb(const std::string& json, std::vector<unsigned char> bin);

// RGBA8 (4 channels) or RGB8 (3) pixels, rows top to bottom, encoded by stb_image_write.
std::vector<unsigned char> encodePng(int width, int height, int channels,
                                     const std::vector<std::uint8_t>& pixels);
std::vector<unsigned char> encodeJpeg(int width, int height, const std::vector<std::uint8_t>& rgb);

// A PNG whose header claims width x height but whose pixel data is a few bytes of nothing: the
// shape of a small file asking for a huge allocation.
std::vector<unsigned char> pngHeaderOnly(std::uint32_t width, std::uint32_t height);

// Builds a glTF document in code. Binary data goes into one buffer, 4-byte aligned, written as a
// data: URI by gltf() or as the BIN chunk by glb(). Every add* returns the new object's index.
class GltfBuilder {
public:
    GltfBuilder(); // asset 2.0 and one scene without nodes

    nlohmann::json& doc() { return mDoc; }

    int addView(const void* data, std::size_t bytes);
    int addAccessor(const void* data, std::size_t bytes, int componentType, const std::string& type,
                    std::size_t count, bool normalized = false);
    // Float accessor of `type` (SCALAR, VEC2, VEC3, VEC4); count is values / components.
    int addFloats(const std::vector<float>& values, const std::string& type);
    int addIndices(const std::vector<std::uint16_t>& indices);
    int addImage(const std::vector<unsigned char>& encoded, const std::string& mimeType);
    // One glTF object appended to the top-level array `key` ("nodes", "materials", ...).
    int add(const std::string& key, nlohmann::json object);
    // A node that is a root of the scene.
    int addRootNode(nlohmann::json node);
    // A one-primitive mesh whose primitive is `primitive`.
    int addMesh(nlohmann::json primitive);
    // A textured quad (POSITION + TEXCOORD_0, 6 indices) mesh with material `material`.
    int addQuadMesh(int material);

    nlohmann::json gltf() const;
    std::vector<unsigned char> glb() const;

private:
    nlohmann::json mDoc;
    std::vector<unsigned char> mBin;
};

} // namespace cliphud::test
