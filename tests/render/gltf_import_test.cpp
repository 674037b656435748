// glTF import: a valid file gives the expected scene, and each kind of broken file gives one
// line that names the file and the problem (never a crash or a huge allocation).

#include "render/scene/gltf_import.h"
#include "tests/support/gltf_samples.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace cliphud::test {
namespace {

GltfSource sourceOf(const std::string& text, const std::string& name = "scene.gltf") {
    GltfSource s;
    s.displayName = name;
    s.bytes.assign(text.begin(), text.end());
    return s;
}

// Imports and returns the error message; fails the test if the import succeeds.
std::string importError(const nlohmann::json& doc) {
    try {
        importGltf(sourceOf(doc.dump(), "broken.gltf"));
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "import succeeded";
    return {};
}

void expectOneLineNamingFile(const std::string& message, const std::string& mentions) {
    EXPECT_EQ(message.rfind("broken.gltf: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(mentions), std::string::npos) << message;
}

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
    nlohmann::json doc = triangleGltf();
    doc["nodes"][1]["children"] = {0};
    doc["scenes"][0]["nodes"] = {1};
    Scene s = importGltf(sourceOf(doc.dump()));
    ASSERT_EQ(s.nodes.size(), 2u);
    EXPECT_EQ(s.nodes[0].name, "cam"); // parents come first
    EXPECT_EQ(s.nodes[1].parent, 0);
    EXPECT_EQ(glm::vec3(s.nodes[1].world[3]), glm::vec3(0.2f, 0.2f, 5.0f));
}

TEST(GltfImport, UnparsableJson) {
    try {
        importGltf(sourceOf("{\"asset\": {\"version\": \"2.0\"", "broken.gltf"));
        FAIL();
    } catch (const SceneError& e) {
        expectOneLineNamingFile(e.what(), "");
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

TEST(GltfImport, MissingExternalBuffer) {
    nlohmann::json doc = triangleGltf();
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

TEST(GltfImport, IndexOutOfRange) {
    nlohmann::json doc = triangleGltf();
    // Point the index accessor at the positions' bytes: the float 1.0f read as unsigned shorts
    // gives 16256, far above the 3 vertices.
    doc["accessors"][1]["bufferView"] = 0;
    doc["accessors"][1]["byteOffset"] = 12;
    expectOneLineNamingFile(importError(doc), "out of range");
}

TEST(GltfImport, AccessorPastTheEndOfItsView) {
    nlohmann::json doc = triangleGltf();
    doc["accessors"][0]["count"] = 4;
    expectOneLineNamingFile(importError(doc), "POSITION accessor 0");
}

TEST(GltfImport, AccessorThatDoesNotExist) {
    nlohmann::json doc = triangleGltf();
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
    expectOneLineNamingFile(importError(doc), "does not exist");
}

TEST(GltfImport, AbsurdCountInATinyFile) {
    nlohmann::json doc = triangleGltf();
    doc["accessors"][0]["count"] = 2000000000;
    std::string message = importError(doc);
    EXPECT_EQ(message.rfind("broken.gltf: ", 0), 0u) << message;
}

TEST(GltfImport, NonFiniteTransform) {
    nlohmann::json doc = triangleGltf();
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

TEST(GltfImport, NodeCycle) {
    nlohmann::json doc = triangleGltf();
    doc["nodes"][0]["children"] = {1};
    doc["nodes"][1]["children"] = {0};
    doc["scenes"][0]["nodes"] = {0};
    expectOneLineNamingFile(importError(doc), "cycle");
}

TEST(GltfImport, MissingMaterial) {
    nlohmann::json doc = triangleGltf();
    doc["meshes"][0]["primitives"][0]["material"] = 3;
    expectOneLineNamingFile(importError(doc), "material");
}

TEST(GltfImport, ExternalResourcesNeedAReader) {
    nlohmann::json doc = triangleGltf();
    doc["buffers"][0]["uri"] = "data.bin";
    expectOneLineNamingFile(importError(doc), "data.bin");
}

} // namespace
} // namespace cliphud::test
