// glTF import: a valid file gives the expected scene, and each kind of broken file gives one
// line that names the file and the problem (never a crash or a huge allocation).

#include "app/io/scene_file.h"
#include "render/log.h"
#include "render/scene/gltf_import.h"
#include "tests/support/log_capture.h"
#include "tests/support/gltf_samples.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>

namespace cliphud::test {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126;
constexpr int kUnsignedByte = 5121;
constexpr int kUnsignedShort = 5123;

GltfSource sourceOf(const std::string& text, const std::string& name = "scene.gltf") {
    GltfSource s;
    s.displayName = name;
    s.bytes.assign(text.begin(), text.end());
    return s;
}

Scene importDoc(const json& doc) {
    return importGltf(sourceOf(doc.dump()));
}

std::string errorOf(const GltfSource& source) {
    try {
        importGltf(source);
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "import succeeded";
    return {};
}

// Imports and returns the error message; fails the test if the import succeeds.
std::string importError(const json& doc) {
    return errorOf(sourceOf(doc.dump(), "broken.gltf"));
}

std::string glbError(const std::vector<unsigned char>& bytes) {
    GltfSource s;
    s.displayName = "broken.glb";
    s.bytes = bytes;
    return errorOf(s);
}

void expectOneLineNaming(const std::string& message, const std::string& file,
                         const std::string& mentions) {
    EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.find('\r'), std::string::npos) << message;
    EXPECT_NE(message.find(mentions), std::string::npos) << message;
}

void expectOneLineNamingFile(const std::string& message, const std::string& mentions) {
    expectOneLineNaming(message, "broken.gltf", mentions);
}

// Collects warnings for the duration of a test.
// Four distinct pixels, rows top to bottom: red, green / blue, white at half alpha.
const std::vector<std::uint8_t> kPixels2x2 = {255, 0, 0,   255, 0,   255, 0,   255,
                                              0,   0, 255, 255, 255, 255, 255, 128};

// A quad textured with `image` (an index into "images") through a new texture and material.
int texturedQuad(GltfBuilder& b, int image) {
    int tex = b.add("textures", {{"source", image}});
    int mat =
        b.add("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}});
    b.addRootNode({{"mesh", b.addQuadMesh(mat)}});
    return mat;
}

// --- what a valid file gives ---------------------------------------------------------------

TEST(GltfImport, TriangleSceneHasItsContent) {
    Scene s = importGltf(sourceOf(triangleGltf().dump()));
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.meshes[0].primitives.size(), 1u);
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.vertices.size(), 3u);
    EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    // No NORMAL attribute: computed from the face, which faces +Z.
    EXPECT_NEAR(p.vertices[0].normal.z, 1.0f, 1e-6f);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].baseColor, glm::vec4(1, 0, 0, 1));
    EXPECT_FLOAT_EQ(s.materials[0].roughness, 0.5f);
    ASSERT_EQ(s.nodes.size(), 2u);
    EXPECT_EQ(glm::vec3(s.nodes[0].world[3]), glm::vec3(0.2f, 0.2f, 0.0f));
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.cameras[0].node, 1);
    EXPECT_EQ(s.triangleCount(), 1u);
}

TEST(GltfImport, GlbContainerLoads) {
    GltfSource s;
    s.displayName = "scene.glb";
    s.bytes = triangleGlb();
    Scene scene = importGltf(s);
    EXPECT_EQ(scene.triangleCount(), 1u);
}

TEST(GltfImport, ChildTransformsCompose) {
    json doc = triangleGltf();
    doc["nodes"][1]["children"] = {0};
    doc["scenes"][0]["nodes"] = {1};
    Scene s = importGltf(sourceOf(doc.dump()));
    ASSERT_EQ(s.nodes.size(), 2u);
    EXPECT_EQ(s.nodes[0].name, "cam"); // parents come first
    EXPECT_EQ(s.nodes[1].parent, 0);
    EXPECT_EQ(glm::vec3(s.nodes[1].world[3]), glm::vec3(0.2f, 0.2f, 5.0f));
}

TEST(GltfImport, FileWithoutScenesStartsFromParentlessNodes) {
    json doc = triangleGltf();
    doc.erase("scene");
    doc.erase("scenes");
    doc["nodes"][1]["children"] = {0};
    Scene s = importDoc(doc);
    ASSERT_EQ(s.nodes.size(), 2u);
    EXPECT_EQ(s.nodes[0].name, "cam");
    EXPECT_EQ(s.nodes[1].parent, 0);
}

TEST(GltfImport, NodesOutsideTheDefaultSceneAreLeftOutAndIndicesRemapped) {
    json doc = triangleGltf();
    // Scene 1 holds only the camera node; it is the default.
    doc["scenes"].push_back({{"nodes", {1}}});
    doc["scene"] = 1;
    Scene s = importDoc(doc);
    ASSERT_EQ(s.nodes.size(), 1u);
    EXPECT_EQ(s.nodes[0].name, "cam");
    EXPECT_EQ(s.cameras[0].node, 0); // glTF node 1 is Scene node 0
}

TEST(GltfImport, PngTextureDecodesToItsPixels) {
    GltfBuilder b;
    int img = b.add("images", {{"uri", dataUri("image/png", encodePng(2, 2, 4, kPixels2x2))},
                               {"name", "checker"}});
    int mat = texturedQuad(b, img);
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].name, "checker");
    EXPECT_EQ(s.images[0].width, 2);
    EXPECT_EQ(s.images[0].height, 2);
    EXPECT_EQ(s.images[0].rgba, kPixels2x2); // first row first: glTF UV (0,0) is the top left
    const TextureRef& t = s.materials[std::size_t(mat)].baseColorTexture;
    EXPECT_EQ(t.image, 0);
    EXPECT_EQ(t.sampler, -1);
    EXPECT_EQ(t.texCoord, 0);
    EXPECT_TRUE(t.valid());
}

TEST(GltfImport, RgbPngGetsOpaqueAlpha) {
    GltfBuilder b;
    std::vector<std::uint8_t> rgb = {10, 20, 30, 40, 50, 60};
    texturedQuad(b, b.add("images", {{"uri", dataUri("image/png", encodePng(2, 1, 3, rgb))}}));
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].rgba, (std::vector<std::uint8_t>{10, 20, 30, 255, 40, 50, 60, 255}));
}

TEST(GltfImport, JpegTextureDecodes) {
    GltfBuilder b;
    std::vector<std::uint8_t> rgb;
    for (int i = 0; i < 16 * 16; ++i) {
        rgb.insert(rgb.end(), {200, 100, 50});
    }
    texturedQuad(b, b.add("images", {{"uri", dataUri("image/jpeg", encodeJpeg(16, 16, rgb))}}));
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.images.size(), 1u);
    ASSERT_EQ(s.images[0].rgba.size(), 16u * 16u * 4u);
    // JPEG is lossy; a flat colour survives within a few steps.
    EXPECT_NEAR(s.images[0].rgba[0], 200, 6);
    EXPECT_NEAR(s.images[0].rgba[1], 100, 6);
    EXPECT_NEAR(s.images[0].rgba[2], 50, 6);
    EXPECT_EQ(s.images[0].rgba[3], 255);
}

TEST(GltfImport, GlbBufferViewImageDecodes) {
    GltfBuilder b;
    texturedQuad(b, b.addImage(encodePng(2, 2, 4, kPixels2x2), "image/png"));
    GltfSource src;
    src.displayName = "scene.glb";
    src.bytes = b.glb();
    Scene s = importGltf(src);
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].rgba, kPixels2x2);
}

TEST(GltfImport, ExternalImageComesThroughTheReader) {
    GltfBuilder b;
    texturedQuad(b, b.add("images", {{"uri", "textures/check.png"}}));
    GltfSource src = sourceOf(b.gltf().dump());
    src.baseDir = "scenes";
    std::vector<std::string> asked;
    src.readResource = [&](const std::string& uri, std::vector<unsigned char>& bytes,
                           std::string&) {
        asked.push_back(uri);
        bytes = encodePng(2, 2, 4, kPixels2x2);
        return true;
    };
    Scene s = importGltf(src);
    EXPECT_EQ(asked, (std::vector<std::string>{"scenes/textures/check.png"}));
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].name, "textures/check.png");
    EXPECT_EQ(s.images[0].rgba, kPixels2x2);
}

TEST(GltfImport, SamplersKeepTheirGlEnums) {
    GltfBuilder b;
    b.add("samplers",
          {{"magFilter", 9728}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 33648}});
    b.add("samplers", json::object());
    int img = b.add("images", {{"uri", dataUri("image/png", encodePng(2, 2, 4, kPixels2x2))}});
    int tex = b.add("textures", {{"source", img}, {"sampler", 1}});
    b.add("materials", {{"emissiveTexture", {{"index", tex}}}});
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.samplers.size(), 2u);
    EXPECT_EQ(s.samplers[0].magFilter, 9728);
    EXPECT_EQ(s.samplers[0].minFilter, 9987);
    EXPECT_EQ(s.samplers[0].wrapS, 33071);
    EXPECT_EQ(s.samplers[0].wrapT, 33648);
    EXPECT_EQ(s.samplers[1].magFilter, 0); // not given
    EXPECT_EQ(s.samplers[1].minFilter, 0);
    EXPECT_EQ(s.samplers[1].wrapS, 10497); // REPEAT by default
    EXPECT_EQ(s.materials[0].emissiveTexture.sampler, 1);
}

TEST(GltfImport, MaterialReadsEveryFactorAndTexture) {
    GltfBuilder b;
    int img = b.add("images", {{"uri", dataUri("image/png", encodePng(2, 2, 4, kPixels2x2))}});
    for (int i = 0; i < 5; ++i) {
        b.add("textures", {{"source", img}});
    }
    b.add("materials",
          {{"name", "everything"},
           {"pbrMetallicRoughness",
            {{"baseColorFactor", {0.5, 0.25, 0.125, 0.75}},
             {"metallicFactor", 0.3},
             {"roughnessFactor", 0.6},
             {"baseColorTexture", {{"index", 0}}},
             {"metallicRoughnessTexture", {{"index", 1}, {"texCoord", 1}}}}},
           {"normalTexture", {{"index", 2}, {"scale", 0.8}}},
           {"occlusionTexture", {{"index", 3}, {"strength", 0.4}, {"texCoord", 1}}},
           {"emissiveTexture", {{"index", 4}}},
           {"emissiveFactor", {1.0, 0.5, 0.0}},
           {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 6.5}}}}}});
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.materials.size(), 1u);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.name, "everything");
    EXPECT_EQ(m.baseColor, glm::vec4(0.5f, 0.25f, 0.125f, 0.75f));
    EXPECT_FLOAT_EQ(m.metallic, 0.3f);
    EXPECT_FLOAT_EQ(m.roughness, 0.6f);
    EXPECT_EQ(m.emissive, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_FLOAT_EQ(m.emissiveStrength, 6.5f);
    EXPECT_TRUE(m.baseColorTexture.valid());
    EXPECT_EQ(m.metallicRoughnessTexture.texCoord, 1);
    EXPECT_TRUE(m.normalTexture.valid());
    EXPECT_FLOAT_EQ(m.normalScale, 0.8f);
    EXPECT_TRUE(m.occlusionTexture.valid());
    EXPECT_EQ(m.occlusionTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(m.occlusionStrength, 0.4f);
    EXPECT_TRUE(m.emissiveTexture.valid());
    EXPECT_EQ(m.emissiveTexture.image, 0);
}

TEST(GltfImport, MaterialDefaultsAreGltfs) {
    GltfBuilder b;
    b.add("materials", json::object());
    Scene s = importDoc(b.gltf());
    const Material& m = s.materials[0];
    EXPECT_EQ(m.baseColor, glm::vec4(1.0f));
    EXPECT_FLOAT_EQ(m.metallic, 1.0f);
    EXPECT_FLOAT_EQ(m.roughness, 1.0f);
    EXPECT_EQ(m.emissive, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(m.emissiveStrength, 1.0f);
    EXPECT_FLOAT_EQ(m.ior, 1.5f);
    EXPECT_FALSE(m.baseColorTexture.valid());
    EXPECT_EQ(m.alphaMode, AlphaMode::Opaque);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.5f);
    EXPECT_FALSE(m.doubleSided);
    EXPECT_FALSE(m.reflective.has_value());
}

TEST(GltfImport, IorIsReadAndAnImpossibleOneRefused) {
    GltfBuilder b;
    b.add("materials", {{"extensions", {{"KHR_materials_ior", {{"ior", 1.33}}}}}});
    b.add("materials", {{"extensions", {{"KHR_materials_ior", {{"ior", 0.0}}}}}});
    Scene s = importDoc(b.gltf());
    EXPECT_FLOAT_EQ(s.materials[0].ior, 1.33f);
    EXPECT_FLOAT_EQ(s.materials[1].ior, 0.0f); // allowed: F0 of 1
    GltfBuilder bad;
    bad.add("materials", {{"extensions", {{"KHR_materials_ior", {{"ior", 0.5}}}}}});
    const std::string e = importError(bad.gltf());
    EXPECT_NE(e.find("ior 0.5"), std::string::npos) << e;
}

TEST(GltfImport, TextureTransformIsRead) {
    GltfBuilder b;
    int img = b.add("images", {{"uri", dataUri("image/png", encodePng(2, 2, 4, kPixels2x2))}});
    int tex = b.add("textures", {{"source", img}});
    b.add("materials", {{"pbrMetallicRoughness",
                         {{"baseColorTexture",
                           {{"index", tex},
                            {"texCoord", 0},
                            {"extensions",
                             {{"KHR_texture_transform",
                               {{"offset", {0.25, 0.5}},
                                {"rotation", 1.5},
                                {"scale", {2.0, 4.0}},
                                {"texCoord", 1}}}}}}}}}});
    Scene s = importDoc(b.gltf());
    const TextureRef& t = s.materials[0].baseColorTexture;
    EXPECT_EQ(t.offset, glm::vec2(0.25f, 0.5f));
    EXPECT_FLOAT_EQ(t.rotation, 1.5f);
    EXPECT_EQ(t.scale, glm::vec2(2.0f, 4.0f));
    EXPECT_EQ(t.texCoord, 1); // the extension's texCoord overrides the textureInfo's
}

TEST(GltfImport, AlphaModesAndDoubleSided) {
    GltfBuilder b;
    b.add("materials", {{"alphaMode", "OPAQUE"}});
    b.add("materials", {{"alphaMode", "MASK"}, {"alphaCutoff", 0.3}, {"doubleSided", true}});
    b.add("materials", {{"alphaMode", "BLEND"}});
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.materials.size(), 3u);
    EXPECT_EQ(s.materials[0].alphaMode, AlphaMode::Opaque);
    EXPECT_FALSE(s.materials[0].doubleSided);
    EXPECT_EQ(s.materials[1].alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(s.materials[1].alphaCutoff, 0.3f);
    EXPECT_TRUE(s.materials[1].doubleSided);
    EXPECT_EQ(s.materials[2].alphaMode, AlphaMode::Blend);
}

TEST(GltfImport, MaterialReflectiveFromExtras) {
    GltfBuilder b;
    b.add("materials", {{"extras", {{"cliphud", {{"reflective", true}}}}}});
    b.add("materials", {{"extras", {{"cliphud", {{"reflective", false}}}}}});
    b.add("materials", {{"extras", {{"author", "someone"}}}});
    Scene s = importDoc(b.gltf());
    EXPECT_EQ(s.materials[0].reflective, std::optional<bool>(true));
    EXPECT_EQ(s.materials[1].reflective, std::optional<bool>(false));
    EXPECT_FALSE(s.materials[2].reflective.has_value());
}

TEST(GltfImport, OutOfRangeFactorsAreClampedWithAWarning) {
    LogCapture log;
    GltfBuilder b;
    b.add("materials", {{"pbrMetallicRoughness", {{"roughnessFactor", 1.5}}}});
    Scene s = importDoc(b.gltf());
    EXPECT_FLOAT_EQ(s.materials[0].roughness, 1.0f);
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("roughnessFactor"), std::string::npos) << log.warnings[0];
}

TEST(GltfImport, PunctualLightsAreReadAndPlaced) {
    GltfBuilder b;
    b.doc()["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc()["extensions"] = {
        {"KHR_lights_punctual",
         {{"lights",
           {{{"type", "directional"},
             {"name", "sun"},
             {"color", {1.0, 0.9, 0.8}},
             {"intensity", 3.0}},
            {{"type", "point"}, {"intensity", 40.0}, {"range", 12.0}},
            {{"type", "spot"},
             {"name", "lamp"},
             {"intensity", 200.0},
             {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}}}}}}};
    // glTF node 0 is the child of node 1, so in parents-first order it becomes Scene node 1.
    b.add("nodes",
          {{"name", "lampHead"}, {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
    b.addRootNode({{"name", "pole"},
                   {"children", {0}},
                   {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].type, Light::Type::Directional);
    EXPECT_EQ(s.lights[0].name, "sun");
    EXPECT_EQ(s.lights[0].colour, glm::vec3(1.0f, 0.9f, 0.8f));
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 3.0f);
    EXPECT_EQ(s.lights[0].node, 0);
    EXPECT_EQ(s.lights[1].type, Light::Type::Point);
    EXPECT_FLOAT_EQ(s.lights[1].range, 12.0f);
    EXPECT_EQ(s.lights[1].colour, glm::vec3(1.0f));
    EXPECT_EQ(s.lights[1].node, -1); // no node places it
    EXPECT_EQ(s.lights[2].type, Light::Type::Spot);
    EXPECT_FLOAT_EQ(s.lights[2].innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(s.lights[2].outerConeAngle, 0.6f);
    EXPECT_FLOAT_EQ(s.lights[2].range, 0.0f); // infinite
    EXPECT_EQ(s.lights[2].node, 1);
    ASSERT_EQ(s.nodes.size(), 2u);
    EXPECT_EQ(s.nodes[1].name, "lampHead");
    EXPECT_EQ(s.nodes[1].light, 2);
    EXPECT_EQ(s.nodes[0].light, 0);
}

TEST(GltfImport, OrthographicCamera) {
    json doc = triangleGltf();
    doc["cameras"].push_back(
        {{"type", "orthographic"},
         {"name", "map"},
         {"orthographic", {{"xmag", 20.0}, {"ymag", 10.0}, {"znear", 0.5}, {"zfar", 300.0}}}});
    doc["nodes"][0]["camera"] = 1;
    Scene s = importDoc(doc);
    ASSERT_EQ(s.cameras.size(), 2u);
    const CameraInfo& c = s.cameras[1];
    EXPECT_FALSE(c.perspective);
    EXPECT_EQ(c.name, "map");
    EXPECT_FLOAT_EQ(c.xmag, 20.0f);
    EXPECT_FLOAT_EQ(c.ymag, 10.0f);
    EXPECT_FLOAT_EQ(c.zNear, 0.5f);
    EXPECT_FLOAT_EQ(c.zFar, 300.0f);
    EXPECT_EQ(c.node, 0);
    EXPECT_TRUE(s.cameras[0].perspective);
}

TEST(GltfImport, TrackFromNodeExtras) {
    json doc = triangleGltf();
    json extras = {{"cliphud",
                    {{"track",
                      {{"label", "Truck 12"},
                       {"kind", "vehicle"},
                       {"priority", 2},
                       {"colour", {1.0, 0.5, 0.0, 1.0}}}}}},
                   {"other", {1, 2, 3}}};
    doc["nodes"][0]["extras"] = extras;
    doc["nodes"][1]["extras"] = {{"cliphud", {{"track", {{"kind", "waypoint"}}}}}};
    Scene s = importDoc(doc);
    ASSERT_TRUE(s.nodes[0].track.has_value());
    const TrackInfo& t = *s.nodes[0].track;
    EXPECT_EQ(t.label, "Truck 12");
    EXPECT_EQ(t.kind, "vehicle");
    EXPECT_EQ(t.priority, 2);
    ASSERT_TRUE(t.colour.has_value());
    EXPECT_EQ(*t.colour, glm::vec4(1.0f, 0.5f, 0.0f, 1.0f));
    // The whole extras object is kept as JSON text.
    EXPECT_EQ(json::parse(s.nodes[0].extrasJson), extras);
    // Defaults: label is the node's name, priority 0, no colour.
    ASSERT_TRUE(s.nodes[1].track.has_value());
    EXPECT_EQ(s.nodes[1].track->label, "cam");
    EXPECT_EQ(s.nodes[1].track->kind, "waypoint");
    EXPECT_EQ(s.nodes[1].track->priority, 0);
    EXPECT_FALSE(s.nodes[1].track->colour.has_value());
}

TEST(GltfImport, NodeWithoutExtrasHasNoTrack) {
    Scene s = importDoc(triangleGltf());
    EXPECT_FALSE(s.nodes[0].track.has_value());
    EXPECT_TRUE(s.nodes[0].extrasJson.empty());
}

TEST(GltfImport, UnknownCliphudKeyIsAWarning) {
    LogCapture log;
    json doc = triangleGltf();
    doc["nodes"][0]["extras"] = {{"cliphud", {{"track", {{"color", {1, 0, 0}}}}}}};
    Scene s = importDoc(doc);
    EXPECT_TRUE(s.nodes[0].track.has_value());
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("'color'"), std::string::npos) << log.warnings[0];
}

TEST(GltfImport, TriangleStripBecomesATriangleList) {
    GltfBuilder b;
    // Five vertices in a zigzag: a strip of three triangles, all wound the same way.
    int pos = b.addFloats({0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0}, "VEC3");
    b.addRootNode({{"mesh", b.addMesh({{"attributes", {{"POSITION", pos}}}, {"mode", 5}})}});
    Scene s = importDoc(b.gltf());
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.mode, PrimitiveMode::Triangles);
    // glTF 3.7.2.1: triangle i is (i, i+1+i%2, i+2-i%2), which keeps the winding.
    EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
    EXPECT_EQ(s.triangleCount(), 3u);
    for (const Vertex& v : p.vertices) {
        EXPECT_NEAR(v.normal.z, -1.0f, 1e-6f); // (0,0)->(0,1)->(1,0) is clockwise seen from +Z
    }
}

TEST(GltfImport, IndexedTriangleFanBecomesATriangleList) {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
    int idx = b.addIndices({0, 1, 2, 3});
    b.addRootNode(
        {{"mesh",
          b.addMesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"mode", 6}})}});
    Scene s = importDoc(b.gltf());
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.mode, PrimitiveMode::Triangles);
    // glTF 3.7.2.1: triangle i is (i+1, i+2, 0).
    EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
    EXPECT_NEAR(p.vertices[0].normal.z, 1.0f, 1e-6f);
}

TEST(GltfImport, NonIndexedTrianglesStayNonIndexed) {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1}, "VEC3");
    b.addRootNode({{"mesh", b.addMesh({{"attributes", {{"POSITION", pos}}}})}});
    Scene s = importDoc(b.gltf());
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_TRUE(p.indices.empty());
    EXPECT_EQ(p.vertices.size(), 6u);
    EXPECT_EQ(s.triangleCount(), 2u);
}

TEST(GltfImport, PointsAndLinesAreKeptOutOfTrianglesWithoutWarnings) {
    // They are drawn now (points_lines_test.cpp): nothing to warn about. Without NORMAL they
    // are marked for unlit drawing and keep no computed normals.
    LogCapture log;
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 1, 1, 0}, "VEC3");
    int lines =
        b.add("meshes",
              {{"name", "wires"},
               {"primitives", {{{"attributes", {{"POSITION", pos}}}, {"mode", 3}}}}}); // LINE_STRIP
    int points =
        b.add("meshes", {{"name", "dots"},
                         {"primitives", {{{"attributes", {{"POSITION", pos}}}, {"mode", 0}}}}});
    b.addRootNode({{"mesh", lines}});
    b.addRootNode({{"mesh", points}});
    GltfSource src = sourceOf(b.gltf().dump(), "lines.gltf");
    Scene s = importGltf(src);
    EXPECT_EQ(s.meshes[0].primitives[0].mode, PrimitiveMode::Lines);
    EXPECT_EQ(s.meshes[0].primitives[0].indices, (std::vector<std::uint32_t>{0, 1, 1, 2}));
    EXPECT_FALSE(s.meshes[0].primitives[0].hasNormals);
    EXPECT_EQ(s.meshes[1].primitives[0].mode, PrimitiveMode::Points);
    EXPECT_FALSE(s.meshes[1].primitives[0].hasNormals);
    EXPECT_EQ(s.triangleCount(), 0u);
    EXPECT_TRUE(log.warnings.empty()) << log.warnings[0];
}

TEST(GltfImport, NormalizedIntegerTexCoords) {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const std::uint8_t uv8[8] = {0, 255, 255, 0, 51, 102, 0, 0}; // padded to 4-byte elements
    const std::uint16_t uv16[6] = {0, 65535, 65535, 0, 13107, 32768};
    int a = b.addAccessor(uv8, 6, kUnsignedByte, "VEC2", 3, true);
    int c = b.addAccessor(uv16, sizeof uv16, kUnsignedShort, "VEC2", 3, true);
    b.addRootNode(
        {{"mesh",
          b.addMesh({{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", a}, {"TEXCOORD_1", c}}}})}});
    Scene s = importDoc(b.gltf());
    const auto& v = s.meshes[0].primitives[0].vertices;
    EXPECT_EQ(v[0].uv0, glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(v[1].uv0, glm::vec2(1.0f, 0.0f));
    EXPECT_NEAR(v[2].uv0.x, 0.2f, 1e-6f);
    EXPECT_NEAR(v[2].uv0.y, 0.4f, 1e-6f);
    EXPECT_EQ(v[0].uv1, glm::vec2(0.0f, 1.0f));
    EXPECT_NEAR(v[2].uv1.x, 0.2f, 1e-6f);
    EXPECT_NEAR(v[2].uv1.y, 32768.0f / 65535.0f, 1e-6f);
}

// COLOR_0 as RGB floats, RGBA normalised bytes and RGBA normalised shorts; a primitive without
// one is white.
TEST(GltfImport, VertexColoursInEveryEncoding) {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int rgb = b.addFloats({1, 0, 0, 0, 0.5f, 0, 2, -1, 0.25f}, "VEC3");
    const std::uint8_t rgba8[12] = {255, 0, 0, 255, 0, 51, 0, 102, 0, 0, 255, 0};
    const std::uint16_t rgba16[12] = {65535, 0, 0, 65535, 0, 0, 13107, 32768, 0, 0, 0, 0};
    int c8 = b.addAccessor(rgba8, sizeof rgba8, kUnsignedByte, "VEC4", 3, true);
    int c16 = b.addAccessor(rgba16, sizeof rgba16, kUnsignedShort, "VEC4", 3, true);
    for (int colours : {rgb, c8, c16}) {
        b.addRootNode(
            {{"mesh", b.addMesh({{"attributes", {{"POSITION", pos}, {"COLOR_0", colours}}}})}});
    }
    b.addRootNode({{"mesh", b.addMesh({{"attributes", {{"POSITION", pos}}}})}});
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.meshes.size(), 4u);
    const auto& f = s.meshes[0].primitives[0].vertices;
    EXPECT_EQ(f[0].colour, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(f[1].colour, glm::vec4(0, 0.5f, 0, 1));
    EXPECT_EQ(f[2].colour, glm::vec4(1, 0, 0.25f, 1)) << "clamped to [0, 1]";
    const auto& u8 = s.meshes[1].primitives[0].vertices;
    EXPECT_EQ(u8[0].colour, glm::vec4(1, 0, 0, 1));
    EXPECT_NEAR(u8[1].colour.y, 0.2f, 1e-6f);
    EXPECT_NEAR(u8[1].colour.w, 0.4f, 1e-6f);
    EXPECT_EQ(u8[2].colour, glm::vec4(0, 0, 1, 0));
    const auto& u16 = s.meshes[2].primitives[0].vertices;
    EXPECT_EQ(u16[0].colour, glm::vec4(1, 0, 0, 1));
    EXPECT_NEAR(u16[1].colour.z, 0.2f, 1e-6f);
    EXPECT_NEAR(u16[1].colour.w, 32768.0f / 65535.0f, 1e-6f);
    EXPECT_EQ(s.meshes[3].primitives[0].vertices[0].colour, glm::vec4(1.0f));
}

TEST(GltfImport, VertexColoursMustMatchThePositions) {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int two = b.addFloats({1, 0, 0, 0, 1, 0}, "VEC3");
    b.addRootNode({{"mesh", b.addMesh({{"attributes", {{"POSITION", pos}, {"COLOR_0", two}}}})}});
    const std::string e = importError(b.gltf());
    EXPECT_NE(e.find("2 COLOR_0 elements for 3 positions"), std::string::npos) << e;
}

TEST(GltfImport, FloatTexCoordsAndGivenNormalsAndTangents) {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int nrm = b.addFloats({0, 0, 2, 0, 0, 1, 0, 0, 1}, "VEC3"); // not unit: normalised
    int tan = b.addFloats({1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, -0.5f}, "VEC4");
    int uv = b.addFloats({0.5f, 0.25f, 1, 1, 0, 0}, "VEC2");
    b.addRootNode(
        {{"mesh",
          b.addMesh(
              {{"attributes",
                {{"POSITION", pos}, {"NORMAL", nrm}, {"TANGENT", tan}, {"TEXCOORD_0", uv}}}})}});
    Scene s = importDoc(b.gltf());
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_TRUE(p.hasTangents);
    EXPECT_EQ(p.vertices[0].normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(p.vertices[0].tangent, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(p.vertices[1].tangent.w, -1.0f);
    EXPECT_EQ(p.vertices[2].tangent.w, -1.0f);
    EXPECT_EQ(p.vertices[0].uv0, glm::vec2(0.5f, 0.25f));
}

TEST(GltfImport, PrimitiveWithoutTangentsSaysSo) {
    Scene s = importDoc(triangleGltf());
    EXPECT_FALSE(s.meshes[0].primitives[0].hasTangents);
}

TEST(GltfImport, AnimationChannelsTargetSceneNodes) {
    GltfBuilder b;
    int times = b.addFloats({0.0f, 1.0f, 2.5f}, "SCALAR");
    int moves = b.addFloats({0, 0, 0, 1, 0, 0, 3, 0, 0}, "VEC3");
    int turns = b.addFloats({0, 0, 0, 2, 0, 0.7071068f, 0, 0.7071068f, 0, 1, 0, 0}, "VEC4");
    int cubicTimes = b.addFloats({0.0f, 4.0f}, "SCALAR");
    int cubicScale = b.addFloats({0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 2, 2, 2, 0, 0, 0}, "VEC3");
    b.add("nodes", {{"name", "car"}});
    b.addRootNode({{"name", "road"}, {"children", {0}}});
    b.add("animations",
          {{"name", "drive"},
           {"samplers",
            {{{"input", times}, {"output", moves}},
             {{"input", times}, {"output", turns}, {"interpolation", "STEP"}},
             {{"input", cubicTimes}, {"output", cubicScale}, {"interpolation", "CUBICSPLINE"}}}},
           {"channels",
            {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
             {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}},
             {{"sampler", 2}, {"target", {{"node", 1}, {"path", "scale"}}}}}}});
    Scene s = importDoc(b.gltf());
    ASSERT_EQ(s.animations.size(), 1u);
    const Animation& a = s.animations[0];
    EXPECT_EQ(a.name, "drive");
    EXPECT_FLOAT_EQ(a.duration, 4.0f);
    ASSERT_EQ(a.channels.size(), 3u);
    EXPECT_EQ(a.channels[0].node, 1); // glTF node 0 ("car") is Scene node 1
    EXPECT_EQ(a.channels[0].path, AnimationPath::Translation);
    EXPECT_EQ(a.channels[1].path, AnimationPath::Rotation);
    EXPECT_EQ(a.channels[2].node, 0);
    EXPECT_EQ(a.channels[2].path, AnimationPath::Scale);
    const AnimationSampler& t = a.samplers[std::size_t(a.channels[0].sampler)];
    EXPECT_EQ(t.interpolation, Interpolation::Linear);
    EXPECT_EQ(t.times, (std::vector<float>{0.0f, 1.0f, 2.5f}));
    EXPECT_EQ(t.values[2], glm::vec4(3, 0, 0, 0));
    const AnimationSampler& r = a.samplers[std::size_t(a.channels[1].sampler)];
    EXPECT_EQ(r.interpolation, Interpolation::Step);
    EXPECT_NEAR(glm::length(r.values[0]), 1.0f, 1e-6f); // (0,0,0,2) normalised
    EXPECT_EQ(r.values[0], glm::vec4(0, 0, 0, 1));
    const AnimationSampler& c = a.samplers[std::size_t(a.channels[2].sampler)];
    EXPECT_EQ(c.interpolation, Interpolation::CubicSpline);
    EXPECT_EQ(c.values.size(), 6u);
    EXPECT_EQ(s.animationDuration(), 4.0f);
}

TEST(GltfImport, WeightsWithoutMorphTargetsAndMatrixChannelsAreSkippedWithWarnings) {
    // Node 0 has no mesh, so no morph targets whose weights could move.
    LogCapture log;
    GltfBuilder b;
    int times = b.addFloats({0.0f, 1.0f}, "SCALAR");
    int weights = b.addFloats({0.0f, 1.0f}, "SCALAR");
    int moves = b.addFloats({0, 0, 0, 1, 0, 0}, "VEC3");
    b.addRootNode(
        {{"name", "posed"}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1}}});
    b.add("animations",
          {{"samplers",
            {{{"input", times}, {"output", weights}}, {{"input", times}, {"output", moves}}}},
           {"channels",
            {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}},
             {{"sampler", 1}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
    Scene s = importDoc(b.gltf());
    EXPECT_TRUE(s.animations[0].channels.empty());
    ASSERT_EQ(log.warnings.size(), 2u);
    EXPECT_NE(log.warnings[0].find("weights"), std::string::npos) << log.warnings[0];
    EXPECT_NE(log.warnings[1].find("matrix"), std::string::npos) << log.warnings[1];
}

TEST(GltfImport, RequiredExtensionsWeDoNotSupportAreRefused) {
    json doc = triangleGltf();
    doc["extensionsUsed"] = {"KHR_materials_anisotropy"};
    doc["extensionsRequired"] = {"KHR_materials_anisotropy"};
    expectOneLineNamingFile(importError(doc), "KHR_materials_anisotropy");
}

TEST(GltfImport, CheckedInSamplesLoadFromDisk) {
    // Real files through app/'s reader: external .bin and .png next to a .gltf, and a .glb.
    std::string dir = std::string(CLIPHUD_GOLDEN_DIR) + "/gltf/";
    Scene textured = loadScene(dir + "textured_quad.gltf");
    ASSERT_EQ(textured.images.size(), 1u);
    EXPECT_EQ(textured.images[0].width, 4);
    EXPECT_EQ(textured.images[0].height, 4);
    EXPECT_TRUE(textured.materials[0].baseColorTexture.valid());
    EXPECT_EQ(textured.triangleCount(), 2u);
    Scene animated = loadScene(dir + "animated_cube.glb");
    ASSERT_EQ(animated.animations.size(), 1u);
    EXPECT_GT(animated.animations[0].duration, 0.0f);
    EXPECT_EQ(animated.lights.size(), 1u);
    EXPECT_TRUE(animated.nodes[0].track.has_value());
}

// Khronos sample models as Debian's assimp-testmodels package ships them: files this project did
// not write. Skipped where the package is not installed.
const char* const kThirdPartyModels = "/usr/share/assimp/models/glTF2/";

bool haveThirdPartyModels() {
    return std::ifstream(std::string(kThirdPartyModels) + "BoxTextured-glTF/BoxTextured.gltf")
        .good();
}

TEST(GltfImport, ThirdPartySampleModelsLoad) {
    if (!haveThirdPartyModels()) {
        GTEST_SKIP() << "assimp-testmodels is not installed";
    }
    std::string dir = kThirdPartyModels;
    for (const char* box :
         {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Binary/BoxTextured.glb",
          "BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
        Scene s = loadScene(dir + box);
        EXPECT_EQ(s.triangleCount(), 12u) << box;
        ASSERT_EQ(s.images.size(), 1u) << box;
        EXPECT_GT(s.images[0].width, 0) << box;
        EXPECT_TRUE(s.materials[0].baseColorTexture.valid()) << box;
    }
    Scene transform = loadScene(dir + "textureTransform/TextureTransformTest.gltf");
    EXPECT_EQ(transform.images.size(), 5u);
    EXPECT_EQ(transform.materials[0].baseColorTexture.offset, glm::vec2(0.5f, 0.0f));
    Scene cameras = loadScene(dir + "cameras/Cameras.gltf");
    ASSERT_EQ(cameras.cameras.size(), 2u);
    EXPECT_FALSE(cameras.cameras[1].perspective);
    // TRIANGLE_FAN and TRIANGLE_STRIP quads from the glTF Asset Generator.
    for (const char* mode : {"Mesh_PrimitiveMode_05.gltf", "Mesh_PrimitiveMode_06.gltf"}) {
        Scene s = loadScene(dir + "glTF-Asset-Generator/Mesh_PrimitiveMode/" + mode);
        EXPECT_EQ(s.triangleCount(), 2u) << mode;
    }
    Scene skin = loadScene(dir + "simple_skin/simple_skin.gltf");
    EXPECT_EQ(skin.animations.size(), 1u);
    // KHR_draco_mesh_compression: every primitive decodes, and the engine has the bounds of
    // its uncompressed .glb (the Draco encoder dropped some degenerate triangles).
    Scene draco = loadScene(dir + "draco/2CylinderEngine.gltf");
    Scene plain = loadScene(dir + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    EXPECT_EQ(draco.compression.dracoPrimitives, 34u);
    ASSERT_EQ(draco.meshes.size(), plain.meshes.size());
    EXPECT_GT(draco.triangleCount(), plain.triangleCount() * 9 / 10);
    Bounds db = draco.bounds();
    Bounds pb = plain.bounds();
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(db.min[axis], pb.min[axis], 0.1f) << axis;
        EXPECT_NEAR(db.max[axis], pb.max[axis], 0.1f) << axis;
    }
}

TEST(GltfImport, ThirdPartyBrokenModelsGiveOneLine) {
    if (!haveThirdPartyModels()) {
        GTEST_SKIP() << "assimp-testmodels is not installed";
    }
    std::string dir = kThirdPartyModels;
    std::map<std::string, std::string> broken = {
        {"IndexOutOfRange/IndexOutOfRange.gltf", "out of range"},
        {"RecursiveNodes/RecursiveNodes.gltf", "cycle"},
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "non-finite"},
        {"MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
    };
    for (const auto& [file, mentions] : broken) {
        try {
            loadScene(dir + file);
            ADD_FAILURE() << file << " loaded";
        } catch (const std::exception& e) {
            expectOneLineNaming(e.what(), dir + file, mentions);
        }
    }
}

// --- what a broken file gives ---------------------------------------------------------------

TEST(GltfImport, UnparsableJson) {
    try {
        importGltf(sourceOf("{\"asset\": {\"version\": \"2.0\"", "broken.gltf"));
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "broken.gltf: not valid JSON at line 1, column 28: the file ends "
                               "before the JSON is complete");
    }
}

TEST(GltfImport, EmptyFile) {
    try {
        importGltf(sourceOf("", "broken.gltf"));
        FAIL();
    } catch (const SceneError& e) {
        expectOneLineNamingFile(e.what(), "empty");
    }
}

// The loader's and its JSON parser's own wording never reaches the user: each message is ours,
// names the file, and gives the position where the parser knows one.
TEST(GltfImport, LoaderErrorsAreInOurWords) {
    json noComponentType = triangleGltf();
    noComponentType["accessors"][0].erase("componentType");
    const struct {
        std::string text;
        std::string message;
    } cases[] = {
        {"{}", "broken.gltf: not a glTF file: under 4 bytes, too short for glTF JSON"},
        {"[1, 2, 3]", "broken.gltf: not a glTF file: the JSON is not an object"},
        {R"({"asset": {"version": "2.0"}, "x": 1e999})",
         "broken.gltf: not valid JSON: the number 1e999 is too large (beyond 1.8e308)"},
        {"{\n  \"asset\": {\"version\": \"2.0\"}\n  \"nodes\": []\n}",
         "broken.gltf: not valid JSON at line 3, column 9: expected ',' or '}' after an object "
         "member"},
        {noComponentType.dump(), "broken.gltf: required property 'componentType' is missing"},
    };
    for (const auto& c : cases) {
        std::string message = errorOf(sourceOf(c.text, "broken.gltf"));
        EXPECT_EQ(message.rfind(c.message, 0), 0u) << message;
        EXPECT_EQ(message.find("json.exception"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(GltfImport, GlbHeaderAndChunkErrorsGiveTheByteOffset) {
    std::vector<unsigned char> glb = makeGlb(R"({"asset": {"version": "2.0"}})", {});
    std::vector<unsigned char> magic = glb;
    magic[3] = 'X';
    EXPECT_EQ(glbError(magic), "broken.glb: not a GLB file: the first 4 bytes are not 'glTF'");
    std::vector<unsigned char> length = glb;
    length[8] = 0xff;
    EXPECT_EQ(
        glbError(length).rfind("broken.glb: GLB header at byte offset 8: says the file is ", 0), 0u)
        << glbError(length);
    EXPECT_EQ(glbError(makeGlb(R"({"asset": {"version": "2.0"}, "nodes": [1 2]})", {})),
              "broken.glb: GLB JSON chunk: not valid JSON at byte offset 62: expected ',' or ']' "
              "after an array element");
}

TEST(GltfImport, MissingExternalBuffer) {
    json doc = triangleGltf();
    doc["buffers"][0]["uri"] = "missing.bin";
    GltfSource s = sourceOf(doc.dump(), "broken.gltf");
    s.readResource = [](const std::string& uri, std::vector<unsigned char>&, std::string& err) {
        err = "resource '" + uri + "' cannot open: No such file or directory";
        return false;
    };
    try {
        importGltf(s);
        FAIL();
    } catch (const SceneError& e) {
        expectOneLineNamingFile(e.what(), "missing.bin");
    }
}

TEST(GltfImport, ExternalResourcesNeedAReader) {
    json doc = triangleGltf();
    doc["buffers"][0]["uri"] = "data.bin";
    expectOneLineNamingFile(importError(doc), "data.bin");
}

// Missing, undecodable and unknown-format images are warnings now, not errors:
// gltf_texture_fallback_test.cpp.

TEST(GltfImport, HugeImageDimensionsInASmallFile) {
    GltfBuilder b;
    texturedQuad(b, b.add("images", {{"uri", dataUri("image/png", pngHeaderOnly(16000, 16000))}}));
    std::string message = importError(b.gltf());
    expectOneLineNamingFile(message, "image 0");
    EXPECT_NE(message.find("16000x16000"), std::string::npos) << message;
}

TEST(GltfImport, IndexOutOfRange) {
    json doc = triangleGltf();
    // Point the index accessor at the positions' bytes: the float 1.0f read as unsigned shorts
    // gives 16256, far above the 3 vertices.
    doc["accessors"][1]["bufferView"] = 0;
    doc["accessors"][1]["byteOffset"] = 12;
    expectOneLineNamingFile(importError(doc), "out of range");
}

TEST(GltfImport, AccessorPastTheEndOfItsView) {
    json doc = triangleGltf();
    doc["accessors"][0]["count"] = 4;
    expectOneLineNamingFile(importError(doc), "POSITION accessor 0");
}

TEST(GltfImport, AccessorOffsetBeyondItsView) {
    json doc = triangleGltf();
    doc["accessors"][0]["byteOffset"] = std::numeric_limits<std::uint64_t>::max() - 3;
    expectOneLineNamingFile(importError(doc), "POSITION accessor 0");
}

TEST(GltfImport, BufferViewPastTheEndOfItsBuffer) {
    json doc = triangleGltf();
    doc["bufferViews"][0]["byteLength"] = 4000;
    expectOneLineNamingFile(importError(doc), "buffer view 0");
}

TEST(GltfImport, AccessorThatDoesNotExist) {
    json doc = triangleGltf();
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
    expectOneLineNamingFile(importError(doc), "does not exist");
}

TEST(GltfImport, AbsurdCountInATinyFile) {
    json doc = triangleGltf();
    doc["accessors"][0]["count"] = 2000000000;
    std::string message = importError(doc);
    expectOneLineNamingFile(message, "POSITION accessor 0 has 2000000000 elements");
}

TEST(GltfImport, HugeByteLengthWithAShortDataUri) {
    json doc = triangleGltf();
    doc["buffers"][0]["byteLength"] = std::uint64_t(1) << 40;
    expectOneLineNamingFile(importError(doc), "buffer's data: URI is not base64 of exactly");
}

TEST(GltfImport, HugeByteLengthInAGlb) {
    json doc = triangleGltf();
    doc["buffers"][0] = {{"byteLength", std::uint64_t(1) << 40}};
    std::vector<unsigned char> bin(44, 0);
    expectOneLineNaming(glbError(makeGlb(doc.dump(), bin)), "broken.glb", "byteLength");
}

TEST(GltfImport, TruncatedGlb) {
    std::vector<unsigned char> glb = triangleGlb();
    glb.resize(glb.size() - 20);  // the BIN chunk now runs past the end
    for (int i = 0; i < 4; ++i) { // and the header admits the new length
        glb[std::size_t(8 + i)] = static_cast<unsigned char>(glb.size() >> (8 * i));
    }
    expectOneLineNaming(glbError(glb), "broken.glb", "BIN chunk");
}

TEST(GltfImport, GlbWithSeveralBuffersOnTheBinChunk) {
    // Each buffer without a uri would get its own copy of the BIN chunk.
    GltfBuilder b;
    b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    json doc = b.doc();
    doc["buffers"] = json::array();
    for (int i = 0; i < 1000; ++i) {
        doc["buffers"].push_back({{"byteLength", 36}});
    }
    std::vector<unsigned char> bin(36, 0);
    expectOneLineNaming(glbError(makeGlb(doc.dump(), bin)), "broken.glb", "no uri");
}

TEST(GltfImport, GlbBufferOfZeroBytes) {
    // tinygltf 2.7 would throw from inside its loader on this one.
    json doc = triangleGltf();
    doc["buffers"][0] = {{"byteLength", 0}};
    std::vector<unsigned char> bin(44, 0);
    expectOneLineNaming(glbError(makeGlb(doc.dump(), bin)), "broken.glb", "buffer 0");
}

TEST(GltfImport, ImageBufferViewPastTheEndOfItsBuffer) {
    GltfBuilder b;
    int img = b.addImage(encodePng(2, 2, 4, kPixels2x2), "image/png");
    texturedQuad(b, img);
    b.doc()["bufferViews"][std::size_t(b.doc()["images"][0]["bufferView"].get<int>())]
           ["byteLength"] = 100000;
    expectOneLineNaming(glbError(b.glb()), "broken.glb", "image 0 (buffer view 0)");
}

TEST(GltfImport, SharedAccessorCannotMultiplyMemory) {
    // One 1 MB position accessor referenced by thousands of primitives: every one would copy
    // it into 64-byte vertices, far beyond what a file this size may decode to.
    GltfBuilder b;
    std::vector<float> positions(3 * 90000, 0.0f);
    int pos = b.addFloats(positions, "VEC3");
    json prims = json::array();
    for (int i = 0; i < 2000; ++i) {
        prims.push_back({{"attributes", {{"POSITION", pos}}}});
    }
    b.add("meshes", {{"primitives", prims}});
    std::string message = importError(b.gltf());
    expectOneLineNamingFile(message, "MiB");
}

TEST(GltfImport, NonFinitePosition) {
    GltfBuilder b;
    int pos =
        b.addFloats({0, 0, 0, 1, std::numeric_limits<float>::quiet_NaN(), 0, 0, 1, 0}, "VEC3");
    b.addRootNode({{"mesh", b.addMesh({{"attributes", {{"POSITION", pos}}}})}});
    std::string message = importError(b.gltf());
    expectOneLineNamingFile(message, "POSITION accessor 0 holds a non-finite value at element 1");
}

TEST(GltfImport, NonFiniteTransform) {
    json doc = triangleGltf();
    // JSON has no NaN literal; 1e999 parses to infinity.
    std::string text = doc.dump();
    auto at = text.find("[0.0,0.0,5.0]");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 13, "[0.0,1e999,5.0]");
    try {
        importGltf(sourceOf(text, "broken.gltf"));
        FAIL();
    } catch (const SceneError& e) {
        expectOneLineNamingFile(e.what(), "");
    }
}

json animatedDoc(const std::vector<float>& times, const std::vector<float>& values,
                 const std::string& interpolation = "LINEAR") {
    GltfBuilder b;
    int in = b.addFloats(times, "SCALAR");
    int out = b.addFloats(values, "VEC3");
    b.addRootNode({{"name", "car"}});
    b.add("animations",
          {{"name", "drive"},
           {"samplers", {{{"input", in}, {"output", out}, {"interpolation", interpolation}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
    return b.gltf();
}

TEST(GltfImport, NonFiniteAnimationValue) {
    float inf = std::numeric_limits<float>::infinity();
    std::string message = importError(animatedDoc({0, 1}, {0, 0, 0, inf, 0, 0}));
    expectOneLineNamingFile(message, "animation output accessor 1 holds a non-finite value");
}

TEST(GltfImport, DecreasingAnimationTimes) {
    std::string message = importError(animatedDoc({0, 2, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}));
    expectOneLineNamingFile(message, "animation 0 'drive' sampler 0 key 2");
    EXPECT_NE(message.find("strictly increase"), std::string::npos) << message;
}

TEST(GltfImport, AnimationOutputCountMismatch) {
    // CUBICSPLINE needs three outputs per key.
    std::string message = importError(animatedDoc({0, 1}, {0, 0, 0, 1, 0, 0}, "CUBICSPLINE"));
    expectOneLineNamingFile(message, "2 output values for 2 keys");
}

TEST(GltfImport, NodeCycle) {
    json doc = triangleGltf();
    doc["nodes"][0]["children"] = {1};
    doc["nodes"][1]["children"] = {0};
    doc["scenes"][0]["nodes"] = {0};
    expectOneLineNamingFile(importError(doc), "cycle");
}

TEST(GltfImport, MissingMaterial) {
    json doc = triangleGltf();
    doc["meshes"][0]["primitives"][0]["material"] = 3;
    expectOneLineNamingFile(importError(doc), "material");
}

TEST(GltfImport, TextureOnAnUnsupportedTexCoordSet) {
    GltfBuilder b;
    int img = b.add("images", {{"uri", dataUri("image/png", encodePng(2, 2, 4, kPixels2x2))}});
    int tex = b.add("textures", {{"source", img}});
    b.add("materials", {{"emissiveTexture", {{"index", tex}, {"texCoord", 2}}}});
    expectOneLineNamingFile(importError(b.gltf()), "TEXCOORD_2");
}

TEST(GltfImport, UnknownAlphaMode) {
    GltfBuilder b;
    b.add("materials", {{"alphaMode", "GLASS"}});
    expectOneLineNamingFile(importError(b.gltf()), "alphaMode 'GLASS'");
}

TEST(GltfImport, TrackWithAWrongType) {
    json doc = triangleGltf();
    doc["nodes"][0]["extras"] = {{"cliphud", {{"track", {{"priority", "high"}}}}}};
    expectOneLineNamingFile(importError(doc), "node 0 'tri' extras.cliphud.track.priority");
}

TEST(GltfImport, NodeRefersToAMissingLight) {
    json doc = triangleGltf();
    doc["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 4}}}};
    expectOneLineNamingFile(importError(doc), "missing light 4");
}

TEST(GltfImport, OrthographicCameraWithZeroMagnification) {
    json doc = triangleGltf();
    doc["cameras"][0] = {
        {"type", "orthographic"},
        {"orthographic", {{"xmag", 0.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}};
    expectOneLineNamingFile(importError(doc), "camera 0");
}

} // namespace
} // namespace cliphud::test
