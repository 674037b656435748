#include "tests/support/gltf_samples.h"

#include <cstdint>
#include <cstring>

namespace cliphud::test {
namespace {

std::vector<unsigned char> triangleBytes() {
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t indices[4] = {0, 1, 2, 0}; // last one is padding to 4 bytes
    std::vector<unsigned char> bytes(sizeof positions + sizeof indices);
    std::memcpy(bytes.data(), positions, sizeof positions);
    std::memcpy(bytes.data() + sizeof positions, indices, sizeof indices);
    return bytes;
}

nlohmann::json document(const nlohmann::json& buffer) {
    using nlohmann::json;
    return json{
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", json::array({0, 1})}}})},
        {"nodes",
         json::array({{{"name", "tri"}, {"mesh", 0}, {"translation", {0.2, 0.2, 0.0}}},
                      {{"name", "cam"}, {"camera", 0}, {"translation", {0.0, 0.0, 5.0}}}})},
        {"cameras",
         json::array({{{"name", "main"},
                       {"type", "perspective"},
                       {"perspective", {{"yfov", 0.7}, {"znear", 0.1}, {"zfar", 100.0}}}}})},
        {"meshes", json::array({{{"name", "triangle"},
                                 {"primitives", json::array({{{"attributes", {{"POSITION", 0}}},
                                                              {"indices", 1},
                                                              {"material", 0}}})}}})},
        {"materials", json::array({{{"name", "red"},
                                    {"pbrMetallicRoughness",
                                     {{"baseColorFactor", {1.0, 0.0, 0.0, 1.0}},
                                      {"metallicFactor", 0.0},
                                      {"roughnessFactor", 0.5}}}}})},
        {"buffers", json::array({buffer})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                                     {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}})},
        {"accessors",
         json::array(
             {{{"bufferView", 0},
               {"componentType", 5126},
               {"count", 3},
               {"type", "VEC3"},
               {"min", {0.0, 0.0, 0.0}},
               {"max", {1.0, 1.0, 0.0}}},
              {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}})},
    };
}

} // namespace

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) {
            v |= std::uint32_t(bytes[i + 1]) << 8;
        }
        if (i + 2 < bytes.size()) {
            v |= bytes[i + 2];
        }
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

nlohmann::json triangleGltf() {
    std::vector<unsigned char> bytes = triangleBytes();
    return document({{"byteLength", bytes.size()},
                     {"uri", "data:application/octet-stream;base64," + base64(bytes)}});
}

std::vector<unsigned char> triangleGlb() {
    std::vector<unsigned char> bin = triangleBytes();
    std::string json = document({{"byteLength", bin.size()}}).dump();
    while (json.size() % 4 != 0) {
        json += ' ';
    }
    auto put32 = [](std::vector<unsigned char>& out, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) {
            out.push_back(static_cast<unsigned char>(v >> (8 * i)));
        }
    };
    std::vector<unsigned char> glb;
    put32(glb, 0x46546C67u); // "glTF"
    put32(glb, 2);
    put32(glb, std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put32(glb, std::uint32_t(json.size()));
    put32(glb, 0x4E4F534Au); // "JSON"
    glb.insert(glb.end(), json.begin(), json.end());
    put32(glb, std::uint32_t(bin.size()));
    put32(glb, 0x004E4942u); // "BIN\0"
    glb.insert(glb.end(), bin.begin(), bin.end());
    return glb;
}

} // namespace cliphud::test
