// glTF skins: skins, JOINTS_n and WEIGHTS_n are imported as the file says (joints mapped to
// scene nodes, weights normalised, unweighted joint indices cleared), and each broken skin
// gives one line naming the file and the problem.

#include "render/log.h"
#include "tests/support/log_capture.h"
#include "tests/support/deform_samples.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>

namespace cliphud::test {
namespace {

using nlohmann::json;

constexpr int kUnsignedByte = 5121;
constexpr int kUnsignedShort = 5123;

// Replaces the quad's JOINTS_n / WEIGHTS_n with new accessors.
void setJoints(GltfBuilder& b, int set, const std::vector<std::uint16_t>& joints, bool shorts) {
    std::vector<std::uint8_t> bytes(joints.begin(), joints.end());
    const int acc =
        shorts ? b.addAccessor(joints.data(), joints.size() * 2, kUnsignedShort, "VEC4",
                               joints.size() / 4)
               : b.addAccessor(bytes.data(), bytes.size(), kUnsignedByte, "VEC4", bytes.size() / 4);
    primitiveOf(b)["attributes"]["JOINTS_" + std::to_string(set)] = acc;
}

void setWeights(GltfBuilder& b, int set, const std::vector<float>& weights) {
    primitiveOf(b)["attributes"]["WEIGHTS_" + std::to_string(set)] = b.addFloats(weights, "VEC4");
}

TEST(GltfSkin, SkinJointsAndWeightsAreImported) {
    Scene s = importBuilder(skinnedQuad(30.0f));
    ASSERT_EQ(s.skins.size(), 1u);
    const Skin& skin = s.skins[0];
    ASSERT_EQ(skin.joints.size(), 2u);
    EXPECT_EQ(s.nodes[std::size_t(skin.joints[0])].name, "root");
    EXPECT_EQ(s.nodes[std::size_t(skin.joints[1])].name, "arm");
    EXPECT_EQ(skin.skeleton, skin.joints[0]);
    EXPECT_EQ(skin.inverseBind[1], glm::translate(glm::mat4(1.0f), glm::vec3(-0.5f, 0, 0)));
    int quad = -1;
    for (std::size_t n = 0; n < s.nodes.size(); ++n) {
        quad = s.nodes[n].name == "quad" ? int(n) : quad;
    }
    ASSERT_GE(quad, 0);
    EXPECT_EQ(s.nodes[std::size_t(quad)].skin, 0);
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.skinSets, 1);
    ASSERT_EQ(p.influences.size(), 4u);
    EXPECT_EQ(p.influences[2].joints, glm::uvec4(1, 0, 0, 0));
    EXPECT_EQ(p.influences[2].weights, glm::vec4(1, 0, 0, 0));
    // Joint 1 moves all four vertices, joint 0 none.
    ASSERT_EQ(p.jointsUsed(), 2u);
    EXPECT_TRUE(p.jointBounds[0].empty);
    EXPECT_EQ(p.jointBounds[1].min, glm::vec3(-1, -0.25f, 0));
    EXPECT_EQ(p.jointBounds[1].max, glm::vec3(1, 0.25f, 0));
}

TEST(GltfSkin, SecondSetShortJointsAndNormalisedByteWeights) {
    GltfBuilder b = skinnedQuad(0.0f);
    setJoints(b, 0, {0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0}, true);
    const std::vector<std::uint8_t> w0 = {51, 51, 0, 0, 51, 51, 0, 0, 51, 51, 0, 0, 51, 51, 0, 0};
    primitiveOf(b)["attributes"]["WEIGHTS_0"] =
        b.addAccessor(w0.data(), w0.size(), kUnsignedByte, "VEC4", 4, true);
    setJoints(b, 1, {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, false);
    setWeights(b, 1, {0.6f, 0, 0, 0, 0.6f, 0, 0, 0, 0.6f, 0, 0, 0, 0.6f, 0, 0, 0});
    Scene s = importBuilder(b);
    const Primitive& p = s.meshes[0].primitives[0];
    ASSERT_EQ(p.skinSets, 2);
    ASSERT_EQ(p.influences.size(), 8u);
    // Vertex 1: set 0 at influences[2], set 1 at influences[3]; 0.2 + 0.2 + 0.6 = 1.
    EXPECT_EQ(p.influences[2].joints, glm::uvec4(0, 1, 0, 0));
    EXPECT_NEAR(p.influences[2].weights.x, 0.2f, 1e-6f);
    EXPECT_NEAR(p.influences[2].weights.y, 0.2f, 1e-6f);
    EXPECT_EQ(p.influences[3].joints, glm::uvec4(1, 0, 0, 0));
    EXPECT_NEAR(p.influences[3].weights.x, 0.6f, 1e-6f);
}

TEST(GltfSkin, WeightsThatDoNotSumToOneAreNormalisedWithAWarning) {
    LogCapture log;
    GltfBuilder b = skinnedQuad(0.0f);
    setJoints(b, 0, {0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0}, false);
    setWeights(b, 0, {1, 1, 0, 0, 3, 1, 0, 0, 0.5f, 0.5f, 0, 0, 0, 0, 0, 0});
    Scene s = importBuilder(b);
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.influences[0].weights, glm::vec4(0.5f, 0.5f, 0, 0));
    EXPECT_EQ(p.influences[1].weights, glm::vec4(0.75f, 0.25f, 0, 0));
    EXPECT_EQ(p.influences[2].weights, glm::vec4(0.5f, 0.5f, 0, 0));
    // No weight at all: the vertex follows its first joint.
    EXPECT_EQ(p.influences[3].weights, glm::vec4(1, 0, 0, 0));
    ASSERT_EQ(log.warnings.size(), 2u);
    EXPECT_NE(log.warnings[0].find("2 vertices whose weights do not sum to 1"), std::string::npos)
        << log.warnings[0];
    EXPECT_NE(log.warnings[1].find("1 vertices with no weight"), std::string::npos)
        << log.warnings[1];
}

TEST(GltfSkin, UnweightedJointIndicesMayBeAnything) {
    GltfBuilder b = skinnedQuad(0.0f);
    setJoints(b, 0, {1, 200, 0, 0, 1, 200, 0, 0, 1, 200, 0, 0, 1, 200, 0, 0}, false);
    Scene s = importBuilder(b);
    const Primitive& p = s.meshes[0].primitives[0];
    EXPECT_EQ(p.influences[0].joints, glm::uvec4(1, 0, 0, 0));
    EXPECT_EQ(p.jointsUsed(), 2u);
}

TEST(GltfSkin, AWeightedJointBeyondTheSkinIsOneLine) {
    GltfBuilder b = skinnedQuad(0.0f);
    setJoints(b, 0, {1, 0, 0, 0, 1, 0, 0, 0, 1, 7, 0, 0, 1, 0, 0, 0}, false);
    setWeights(b, 0, {1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0});
    expectOneLine(importError(b), "uses skin 0 of 2 joints, but mesh 0 primitive 0 vertex 2 is "
                                  "weighted to joint 7");
}

TEST(GltfSkin, BrokenSkinsAreOneLine) {
    {
        GltfBuilder b = skinnedQuad(0.0f);
        setJoints(b, 0, {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, false); // 3 for 4 vertices
        expectOneLine(importError(b), "has 3 JOINTS_0 elements for 4 positions");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        setWeights(b, 0, {1, 0, 0, 0, 1, 0, 0, 0});
        expectOneLine(importError(b), "has 2 WEIGHTS_0 elements for 4 positions");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        primitiveOf(b)["attributes"].erase("WEIGHTS_0");
        expectOneLine(importError(b), "has JOINTS_0 without WEIGHTS_0");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        setJoints(b, 1, {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, false);
        setWeights(b, 1, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
        primitiveOf(b)["attributes"].erase("JOINTS_0");
        primitiveOf(b)["attributes"].erase("WEIGHTS_0");
        expectOneLine(importError(b), "has JOINTS_1 without JOINTS_0");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        primitiveOf(b)["attributes"]["JOINTS_0"] =
            b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
        expectOneLine(importError(b), "JOINTS_0 accessor");
        expectOneLine(importError(b), "must hold unsigned bytes or shorts");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        setWeights(b, 0, {1, 0, 0, 0, 1, 0, 0, 0, 1.5f, -0.5f, 0, 0, 1, 0, 0, 0});
        expectOneLine(importError(b), "holds a negative weight at element 2");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        b.doc()["skins"][0]["joints"] = {0, 9};
        expectOneLine(importError(b), "skin 0 joint 1 is node 9, which does not exist");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        b.doc()["skins"][0]["joints"] = {0, 1, 2};
        expectOneLine(importError(b), "has 2 inverse bind matrices for 3 joints");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        b.doc()["nodes"][2]["skin"] = 3;
        expectOneLine(importError(b), "refers to missing skin 3");
    }
    {
        GltfBuilder b = skinnedQuad(0.0f);
        b.doc()["skins"][0]["joints"] = json::array();
        expectOneLine(importError(b), "has no joints");
    }
    {
        // A joint that is not part of the default scene cannot be placed.
        GltfBuilder b = skinnedQuad(0.0f);
        b.add("nodes", {{"name", "elsewhere"}});
        b.doc()["skins"][0]["joints"] = {0, 3};
        expectOneLine(importError(b), "whose joint 1 (node 3) is not in the default scene");
    }
}

TEST(GltfSkin, ASkinWithoutJointsInTheMeshIsIgnoredWithAWarning) {
    LogCapture log;
    GltfBuilder b = skinnedQuad(0.0f);
    primitiveOf(b)["attributes"].erase("JOINTS_0");
    primitiveOf(b)["attributes"].erase("WEIGHTS_0");
    Scene s = importBuilder(b);
    EXPECT_EQ(s.nodes.back().skin, -1);
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("its mesh has no JOINTS_0"), std::string::npos)
        << log.warnings[0];
}

TEST(GltfSkin, WithoutInverseBindMatricesTheyAreIdentity) {
    GltfBuilder b = skinnedQuad(0.0f);
    b.doc()["skins"][0].erase("inverseBindMatrices");
    LogCapture log;
    Scene s = importBuilder(b);
    EXPECT_EQ(s.skins[0].inverseBind, std::vector<glm::mat4>(2, glm::mat4(1.0f)));
    // glTF allows leaving them out, so it is no warning (which --strict would make an error).
    EXPECT_TRUE(log.warnings.empty()) << log.warnings.front();
}

} // namespace
} // namespace cliphud::test
