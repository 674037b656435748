// KHR_mesh_quantization: positions and texture coordinates stored as 8- or 16-bit integers
// (normalised or plain values, the node or texture transform undoing the scale) and normals
// and tangents as normalised signed ones import to the values the float file has, and draw the
// same image; the types the extension does not allow a use are refused in one line.

#include "render/scene/scene.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/import_doc.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

using nlohmann::json;

constexpr int kByte = 5120;
constexpr int kUnsignedByte = 5121;
constexpr int kShort = 5122;
constexpr int kUnsignedShort = 5123;

// A 2 x 2 quad facing +z with a checker texture: floats, or quantised as gltfpack stores it
// (positions as shorts of 1/100 m scaled back by the node, normals as normalised bytes, uvs
// as normalised unsigned shorts).
json quadDoc(bool quantized) {
    GltfBuilder b;
    const std::vector<std::uint8_t> checker = {255, 255, 255, 255, 30,  60,  200, 255,
                                               30,  60,  200, 255, 255, 255, 255, 255};
    int image = b.addImage(encodePng(2, 2, 4, checker), "image/png");
    b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
    int tex = b.add("textures", {{"source", image}, {"sampler", 0}});
    int mat =
        b.add("materials", {{"pbrMetallicRoughness",
                             {{"baseColorTexture", {{"index", tex}}}, {"metallicFactor", 0}}}});
    int pos, nrm, uv;
    json node = json::object();
    if (quantized) {
        // VEC3 of shorts padded to 8 bytes and of bytes to 4: vertex strides are 4-aligned.
        const std::int16_t p[16] = {-100, -100, 0, 0, 100,  -100, 0, 0,
                                    100,  100,  0, 0, -100, 100,  0, 0};
        const std::int8_t n[16] = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0};
        const std::uint16_t t[8] = {0, 65535, 65535, 65535, 65535, 0, 0, 0};
        pos = b.addAccessor(p, sizeof p, kShort, "VEC3", 4);
        nrm = b.addAccessor(n, sizeof n, kByte, "VEC3", 4, true);
        uv = b.addAccessor(t, sizeof t, kUnsignedShort, "VEC2", 4, true);
        b.doc()["bufferViews"][b.doc()["accessors"][std::size_t(pos)]["bufferView"].get<int>()]
               ["byteStride"] = 8;
        b.doc()["bufferViews"][b.doc()["accessors"][std::size_t(nrm)]["bufferView"].get<int>()]
               ["byteStride"] = 4;
        node["scale"] = {0.01, 0.01, 0.01};
        b.doc()["extensionsUsed"] = {"KHR_mesh_quantization"};
        b.doc()["extensionsRequired"] = {"KHR_mesh_quantization"};
    } else {
        pos = b.addFloats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
        nrm = b.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
        uv = b.addFloats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
    }
    node["mesh"] =
        b.addMesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
                   {"indices", b.addIndices({0, 1, 2, 0, 2, 3})},
                   {"material", mat}});
    b.addRootNode(node);
    return b.gltf();
}

// World-space vertex positions of the scene's only primitive.
std::vector<glm::vec3> worldPositions(const Scene& s) {
    std::vector<glm::vec3> out;
    for (const Vertex& v : s.meshes.at(0).primitives.at(0).vertices) {
        out.push_back(glm::vec3(s.nodes.at(0).world * glm::vec4(v.position, 1.0f)));
    }
    return out;
}

TEST(MeshQuantization, QuantizedQuadImportsToTheFloatOne) {
    Scene plain = importJson(quadDoc(false));
    Scene quantized = importJson(quadDoc(true));
    EXPECT_TRUE(quantized.compression.quantized);
    EXPECT_FALSE(plain.compression.quantized);
    std::vector<glm::vec3> a = worldPositions(plain);
    std::vector<glm::vec3> b = worldPositions(quantized);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(glm::distance(a[i], b[i]), 0.0f, 1e-6f) << i;
        const Vertex& va = plain.meshes[0].primitives[0].vertices[i];
        const Vertex& vb = quantized.meshes[0].primitives[0].vertices[i];
        EXPECT_EQ(va.normal, vb.normal) << i;
        EXPECT_EQ(va.uv0, vb.uv0) << i;
    }
    // The local positions are the stored integers as plain values.
    EXPECT_EQ(quantized.meshes[0].primitives[0].vertices[2].position, glm::vec3(100, 100, 0));
}

class MeshQuantizationGl : public GlTest {};

TEST_F(MeshQuantizationGl, QuantizedQuadDrawsLikeTheFloatOne) {
    std::vector<float> plain = frontHdrImage(importJson(quadDoc(false)), 48);
    std::vector<float> quantized = frontHdrImage(importJson(quadDoc(true)), 48);
    ASSERT_EQ(plain.size(), std::size_t(48 * 48 * 4));
    ASSERT_EQ(plain.size(), quantized.size());
    // The check can fail: the texture's two colours both show, and differ from each other.
    float minR = 1e9f, maxR = -1e9f, worst = 0.0f;
    for (std::size_t i = 0; i < plain.size(); i += 4) {
        minR = std::min(minR, plain[i]);
        maxR = std::max(maxR, plain[i]);
        for (std::size_t c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(plain[i + c] - quantized[i + c]));
        }
    }
    EXPECT_GT(maxR - minR, 0.2f);
    EXPECT_LT(worst, 1e-3f);
}

// --- conversions and refusals ---------------------------------------------------------------

// A triangle with `attribute` given as `count` elements of raw bytes `data`.
json triangleWith(const std::string& attribute, const void* data, std::size_t bytes,
                  int componentType, const std::string& type, bool normalized) {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int a = b.addAccessor(data, bytes, componentType, type, 3, normalized);
    json attrs = {{"POSITION", pos}};
    attrs[attribute] = a; // POSITION replaces the float one
    b.addRootNode({{"mesh", b.addMesh({{"attributes", attrs}})}});
    return b.gltf();
}

TEST(MeshQuantization, NormalisedSignedValuesFollowTheSpec) {
    // max(c / 127, -1): -128 and -127 are both -1.
    const std::int8_t n[9] = {-128, 0, 0, 0, -127, 0, 0, 0, 64};
    Scene s = importJson(triangleWith("POSITION", n, sizeof n, kByte, "VEC3", true));
    const auto& v = s.meshes[0].primitives[0].vertices;
    EXPECT_EQ(v[0].position, glm::vec3(-1, 0, 0));
    EXPECT_EQ(v[1].position, glm::vec3(0, -1, 0));
    EXPECT_EQ(v[2].position, glm::vec3(0, 0, 64.0f / 127.0f));
    const std::int16_t sh[9] = {-32768, 32767, 0, 16384, 0, 0, 0, 0, -1};
    Scene t = importJson(triangleWith("POSITION", sh, sizeof sh, kShort, "VEC3", true));
    EXPECT_EQ(t.meshes[0].primitives[0].vertices[0].position, glm::vec3(-1, 1, 0));
    EXPECT_NEAR(t.meshes[0].primitives[0].vertices[1].position.x, 16384.0f / 32767.0f, 1e-7f);
    const std::uint8_t ub[9] = {255, 0, 7, 0, 0, 0, 0, 0, 0};
    Scene u = importJson(triangleWith("POSITION", ub, sizeof ub, kUnsignedByte, "VEC3", false));
    EXPECT_EQ(u.meshes[0].primitives[0].vertices[0].position, glm::vec3(255, 0, 7));
}

TEST(MeshQuantization, IntegerTexCoordsAsPlainValues) {
    const std::int16_t uv[6] = {-3, 4, 1000, 0, 0, -1};
    Scene s = importJson(triangleWith("TEXCOORD_0", uv, sizeof uv, kShort, "VEC2", false));
    EXPECT_EQ(s.meshes[0].primitives[0].vertices[0].uv0, glm::vec2(-3, 4));
    EXPECT_EQ(s.meshes[0].primitives[0].vertices[1].uv0, glm::vec2(1000, 0));
    const std::int8_t b[6] = {127, -127, 0, 0, 0, 0};
    Scene t = importJson(triangleWith("TEXCOORD_1", b, sizeof b, kByte, "VEC2", true));
    EXPECT_EQ(t.meshes[0].primitives[0].vertices[0].uv1, glm::vec2(1, -1));
}

TEST(MeshQuantization, NormalsMustBeNormalisedSignedIntegers) {
    const std::uint8_t ub[12] = {0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0};
    std::string unsignedNormals =
        importFailure(triangleWith("NORMAL", ub, 9, kUnsignedByte, "VEC3", true));
    expectOneLine(
        unsignedNormals, "broken.gltf",
        {"NORMAL accessor 1 holds unsigned bytes", "floats or normalized signed bytes or shorts"});
    const std::int16_t sh[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::string plainNormals =
        importFailure(triangleWith("NORMAL", sh, sizeof sh, kShort, "VEC3", false));
    expectOneLine(plainNormals, "broken.gltf",
                  {"NORMAL accessor 1 holds shorts that are not normalized"});
    const std::int8_t t[12] = {127, 0, 0, 127, 127, 0, 0, 127, 127, 0, 0, 127};
    Scene tangents = importJson(triangleWith("TANGENT", t, sizeof t, kByte, "VEC4", true));
    EXPECT_TRUE(tangents.meshes[0].primitives[0].hasTangents);
    EXPECT_EQ(tangents.meshes[0].primitives[0].vertices[0].tangent, glm::vec4(1, 0, 0, 1));
    std::string intTangents =
        importFailure(triangleWith("TANGENT", t, sizeof t, kByte, "VEC4", false));
    expectOneLine(intTangents, "broken.gltf", {"TANGENT accessor 1", "not normalized"});
}

TEST(MeshQuantization, IntIsNoQuantizedType) {
    const std::int32_t i[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::string m = importFailure(triangleWith("POSITION", i, sizeof i, 5125, "VEC3", false));
    expectOneLine(m, "broken.gltf", {"POSITION accessor 1 holds unsigned ints"});
}

TEST(MeshQuantization, AnimationOutputsStayFloats) {
    GltfBuilder b;
    int times = b.addFloats({0, 1}, "SCALAR");
    const std::int16_t moves[6] = {0, 0, 0, 100, 0, 0};
    int out = b.addAccessor(moves, sizeof moves, kShort, "VEC3", 2);
    b.addRootNode({{"name", "n"}});
    b.add("animations",
          {{"samplers", {{{"input", times}, {"output", out}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
    expectOneLine(importFailure(b.gltf()), "broken.gltf",
                  {"animation output accessor 1 holds shorts", "must hold floats"});
}

} // namespace
} // namespace cliphud::test
