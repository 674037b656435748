#include "tests/support/gltf_samples.h"

#include <stb/stb_image_write.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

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

std::string dataUri(const std::string& mimeType, const std::vector<unsigned char>& bytes) {
    return "data:" + mimeType + ";base64," + base64(bytes);
}

std::vector<unsigned char> triangleGlb() {
    return makeGlb(document({{"byteLength", triangleBytes().size()}}).dump(), triangleBytes());
}

std::vector<unsigned char> makeGlb(const std::string& jsonText, std::vector<unsigned char> bin) {
    std::string json = jsonText;
    while (json.size() % 4 != 0) {
        json += ' ';
    }
    while (bin.size() % 4 != 0) {
        bin.push_back(0);
    }
    auto put32 = [](std::vector<unsigned char>& out, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) {
            out.push_back(static_cast<unsigned char>(v >> (8 * i)));
        }
    };
    std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
    std::vector<unsigned char> glb;
    put32(glb, 0x46546C67u); // "glTF"
    put32(glb, 2);
    put32(glb, std::uint32_t(total));
    put32(glb, std::uint32_t(json.size()));
    put32(glb, 0x4E4F534Au); // "JSON"
    glb.insert(glb.end(), json.begin(), json.end());
    if (!bin.empty()) {
        put32(glb, std::uint32_t(bin.size()));
        put32(glb, 0x004E4942u); // "BIN\0"
        glb.insert(glb.end(), bin.begin(), bin.end());
    }
    return glb;
}

namespace {

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    auto* p = static_cast<unsigned char*>(data);
    out->insert(out->end(), p, p + size);
}

std::uint32_t crc32(const unsigned char* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) {
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
        }
    }
    return c ^ 0xFFFFFFFFu;
}

void pngChunk(std::vector<unsigned char>& out, const char* type,
              const std::vector<unsigned char>& data) {
    auto put32be = [&](std::uint32_t v) {
        for (int i = 3; i >= 0; --i) {
            out.push_back(static_cast<unsigned char>(v >> (8 * i)));
        }
    };
    put32be(std::uint32_t(data.size()));
    std::size_t typeAt = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put32be(crc32(out.data() + typeAt, 4 + data.size()));
}

} // namespace

std::vector<unsigned char> encodePng(int width, int height, int channels,
                                     const std::vector<std::uint8_t>& pixels) {
    std::vector<unsigned char> out;
    if (!stbi_write_png_to_func(appendBytes, &out, width, height, channels, pixels.data(),
                                width * channels)) {
        throw std::runtime_error("stbi_write_png_to_func failed");
    }
    return out;
}

std::vector<unsigned char> encodeJpeg(int width, int height, const std::vector<std::uint8_t>& rgb) {
    std::vector<unsigned char> out;
    if (!stbi_write_jpg_to_func(appendBytes, &out, width, height, 3, rgb.data(), 95)) {
        throw std::runtime_error("stbi_write_jpg_to_func failed");
    }
    return out;
}

std::vector<unsigned char> pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
    std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> ihdr;
    for (std::uint32_t v : {width, height}) {
        for (int i = 3; i >= 0; --i) {
            ihdr.push_back(static_cast<unsigned char>(v >> (8 * i)));
        }
    }
    ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0}); // 8-bit RGBA, deflate, no filter, no interlace
    pngChunk(out, "IHDR", ihdr);
    // A zlib stream of a single empty stored block: valid, and no pixels at all.
    pngChunk(out, "IDAT", {0x78, 0x01, 0x01, 0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x01});
    pngChunk(out, "IEND", {});
    return out;
}

GltfBuilder::GltfBuilder() {
    mDoc = {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", nlohmann::json::array({{{"nodes", nlohmann::json::array()}}})}};
}

int GltfBuilder::add(const std::string& key, nlohmann::json object) {
    if (!mDoc.contains(key)) {
        mDoc[key] = nlohmann::json::array();
    }
    mDoc[key].push_back(std::move(object));
    return int(mDoc[key].size()) - 1;
}

int GltfBuilder::addView(const void* data, std::size_t bytes) {
    while (mBin.size() % 4 != 0) {
        mBin.push_back(0);
    }
    std::size_t offset = mBin.size();
    const auto* p = static_cast<const unsigned char*>(data);
    mBin.insert(mBin.end(), p, p + bytes);
    return add("bufferViews", {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
}

int GltfBuilder::addAccessor(const void* data, std::size_t bytes, int componentType,
                             const std::string& type, std::size_t count, bool normalized) {
    int view = addView(data, bytes);
    nlohmann::json acc = {
        {"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (normalized) {
        acc["normalized"] = true;
    }
    return add("accessors", acc);
}

int GltfBuilder::addFloats(const std::vector<float>& values, const std::string& type) {
    std::size_t components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    return addAccessor(values.data(), values.size() * sizeof(float), 5126, type,
                       values.size() / components);
}

int GltfBuilder::addIndices(const std::vector<std::uint16_t>& indices) {
    return addAccessor(indices.data(), indices.size() * 2, 5123, "SCALAR", indices.size());
}

int GltfBuilder::addImage(const std::vector<unsigned char>& encoded, const std::string& mimeType) {
    int view = addView(encoded.data(), encoded.size());
    return add("images", {{"bufferView", view}, {"mimeType", mimeType}});
}

int GltfBuilder::addRootNode(nlohmann::json node) {
    int index = add("nodes", std::move(node));
    mDoc["scenes"][0]["nodes"].push_back(index);
    return index;
}

int GltfBuilder::addMesh(nlohmann::json primitive) {
    return add("meshes", {{"primitives", nlohmann::json::array({std::move(primitive)})}});
}

int GltfBuilder::addQuadMesh(int material) {
    int pos = addFloats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    int uv = addFloats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
    int idx = addIndices({0, 1, 2, 0, 2, 3});
    nlohmann::json prim = {{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}},
                           {"indices", idx}};
    if (material >= 0) {
        prim["material"] = material;
    }
    return addMesh(prim);
}

nlohmann::json GltfBuilder::gltf() const {
    nlohmann::json out = mDoc;
    if (!mBin.empty()) {
        out["buffers"] = nlohmann::json::array(
            {{{"byteLength", mBin.size()}, {"uri", dataUri("application/octet-stream", mBin)}}});
    }
    return out;
}

std::vector<unsigned char> GltfBuilder::glb() const {
    nlohmann::json out = mDoc;
    if (!mBin.empty()) {
        out["buffers"] = nlohmann::json::array({{{"byteLength", mBin.size()}}});
    }
    return makeGlb(out.dump(), mBin);
}

} // namespace cliphud::test
