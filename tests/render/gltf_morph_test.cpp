// glTF morph targets: deltas, the mesh's and the node's default weights, and weights animation
// channels, imported and played as the glTF spec says; broken ones give one line.

#include "render/log.h"
#include "render/scene/animation.h"
#include "tests/support/deform_samples.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

using nlohmann::json;

// Adds an animation of the quad node's weights: `values` per key (x3 for CUBICSPLINE).
void animateWeights(GltfBuilder& b, const std::vector<float>& times,
                    const std::vector<float>& values, const std::string& interpolation) {
    const int in = b.addFloats(times, "SCALAR");
    const int out = b.addFloats(values, "SCALAR");
    b.add("animations",
          {{"samplers", {{{"input", in}, {"output", out}, {"interpolation", interpolation}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
}

TEST(GltfMorph, TargetsAndDefaultWeightsAreImported) {
    GltfBuilder b = morphedQuad(0.5f);
    const int normals = b.addFloats({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}, "VEC3");
    const int tangents = b.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    primitiveOf(b)["targets"].push_back({{"NORMAL", normals}, {"TANGENT", tangents}});
    b.doc()["meshes"][0]["weights"] = {0.25, 0.75};
    b.doc()["nodes"][0]["weights"] = {0.5, 0.1};
    Scene s = importBuilder(b);
    const Primitive& p = s.meshes[0].primitives[0];
    ASSERT_EQ(p.targets.size(), 2u);
    ASSERT_EQ(p.targets[0].position.size(), 4u);
    EXPECT_EQ(p.targets[0].position[3], glm::vec3(1, 0, 0));
    EXPECT_TRUE(p.targets[0].normal.empty());
    EXPECT_EQ(p.targets[0].positionDeltas.max, glm::vec3(1, 0, 0));
    EXPECT_EQ(p.targets[0].positionDeltas.min, glm::vec3(0, 0, 0));
    EXPECT_TRUE(p.targets[1].position.empty());
    EXPECT_EQ(p.targets[1].normal[0], glm::vec3(0, 1, 0));
    EXPECT_EQ(p.targets[1].tangent[2], glm::vec3(0, 0, 1));
    EXPECT_EQ(s.meshes[0].weights, (std::vector<float>{0.25f, 0.75f}));
    // The node's weights override the mesh's.
    EXPECT_EQ(s.nodes[0].weights, (std::vector<float>{0.5f, 0.1f}));
    b.doc()["nodes"][0].erase("weights");
    EXPECT_EQ(importBuilder(b).nodes[0].weights, (std::vector<float>{0.25f, 0.75f}));
    // Neither: all zero.
    b.doc()["meshes"][0].erase("weights");
    EXPECT_EQ(importBuilder(b).nodes[0].weights, (std::vector<float>{0.0f, 0.0f}));
}

TEST(GltfMorph, DozensOfTargetsAreKept) {
    GltfBuilder b = morphedQuad(0.0f);
    std::vector<double> weights;
    for (int t = 1; t < 60; ++t) {
        const float d = float(t) * 0.01f;
        primitiveOf(b)["targets"].push_back(
            {{"POSITION", b.addFloats({0, d, 0, 0, d, 0, 0, d, 0, 0, d, 0}, "VEC3")}});
    }
    weights.assign(60, 0.0);
    weights[42] = 1.0;
    b.doc()["meshes"][0]["weights"] = weights;
    b.doc()["nodes"][0].erase("weights");
    Scene s = importBuilder(b);
    ASSERT_EQ(s.meshes[0].primitives[0].targets.size(), 60u);
    ASSERT_EQ(s.nodes[0].weights.size(), 60u);
    EXPECT_EQ(s.nodes[0].weights[42], 1.0f);
    EXPECT_NEAR(s.meshes[0].primitives[0].targets[42].position[0].y, 0.42f, 1e-6f);
}

TEST(GltfMorph, OtherAttributesOfATargetAreIgnoredWithAWarning) {
    std::vector<std::string> warnings;
    setLogSink([&](LogLevel level, std::string_view m) {
        if (level == LogLevel::Warning) {
            warnings.emplace_back(m);
        }
    });
    GltfBuilder b = morphedQuad(0.0f);
    primitiveOf(b)["targets"][0]["TEXCOORD_0"] = b.addFloats({0, 0, 0, 0, 0, 0, 0, 0}, "VEC2");
    importBuilder(b);
    setLogSink({});
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("morph target 0 moves TEXCOORD_0, which is ignored"),
              std::string::npos)
        << warnings[0];
}

TEST(GltfMorph, BrokenTargetsAndWeightsAreOneLine) {
    {
        GltfBuilder b = morphedQuad(0.0f);
        primitiveOf(b)["targets"][0]["POSITION"] = b.addFloats({1, 0, 0, 1, 0, 0}, "VEC3");
        expectOneLine(importError(b), "morph target 0 has 2 POSITION deltas for 4 positions");
    }
    {
        GltfBuilder b = morphedQuad(0.0f);
        b.doc()["meshes"][0]["weights"] = {0.0, 1.0};
        expectOneLine(importError(b), "mesh 0 has 2 morph weights for 1 morph targets");
    }
    {
        GltfBuilder b = morphedQuad(0.0f);
        b.doc()["nodes"][0]["weights"] = {0.0, 1.0, 2.0};
        expectOneLine(importError(b), "node 0 'quad' has 3 morph weights for 1 morph targets");
    }
    {
        GltfBuilder b = morphedQuad(0.0f);
        json second = primitiveOf(b);
        second.erase("targets");
        b.doc()["meshes"][0]["primitives"].push_back(second);
        expectOneLine(importError(b), "primitive 1 has 0 morph targets, but primitive 0 has 1");
    }
    {
        GltfBuilder b = morphedQuad(0.0f);
        primitiveOf(b)["targets"][0]["NORMAL"] = b.addFloats({0, 0, 0, 0, 0, 0, 0, 0}, "VEC2");
        expectOneLine(importError(b), "morph NORMAL accessor");
    }
    {
        // Three keys of one weight want three values, not four.
        GltfBuilder b = morphedQuad(0.0f);
        animateWeights(b, {0, 1, 2}, {0, 1, 0, 1}, "LINEAR");
        expectOneLine(importError(b), "has 4 output weights for 3 keys of 1 morph targets");
    }
    {
        GltfBuilder b = morphedQuad(0.0f);
        animateWeights(b, {0, 1}, {0, 1, 0, 1}, "CUBICSPLINE");
        expectOneLine(importError(b), "CUBICSPLINE needs 3 values per target per key");
    }
}

TEST(GltfMorph, WeightChannelsPlayLinearStepAndCubicSpline) {
    // Two targets, keys at 0, 1 and 3 s.
    GltfBuilder base = morphedQuad(0.0f);
    primitiveOf(base)["targets"].push_back(
        {{"POSITION", base.addFloats({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}, "VEC3")}});
    base.doc()["nodes"][0]["weights"] = {0.0, 0.0};
    base.doc()["meshes"][0]["weights"] = {0.0, 0.0};

    GltfBuilder linear = base;
    animateWeights(linear, {0, 1, 3}, {0, 1, /**/ 1, 0, /**/ 0.5f, 0.5f}, "LINEAR");
    Scene s = importBuilder(linear);
    ASSERT_EQ(s.animations.size(), 1u);
    ASSERT_EQ(s.animations[0].channels.size(), 1u);
    EXPECT_EQ(s.animations[0].channels[0].path, AnimationPath::Weights);
    EXPECT_EQ(s.animations[0].samplers[0].weightCount, 2u);
    animateScene(s, 0.25f, false);
    EXPECT_NEAR(s.nodes[0].weights[0], 0.25f, 1e-6f);
    EXPECT_NEAR(s.nodes[0].weights[1], 0.75f, 1e-6f);
    animateScene(s, 2.0f, false);
    EXPECT_NEAR(s.nodes[0].weights[0], 0.75f, 1e-6f);
    EXPECT_NEAR(s.nodes[0].weights[1], 0.25f, 1e-6f);
    animateScene(s, 7.0f, false); // after the last key: its value
    EXPECT_NEAR(s.nodes[0].weights[0], 0.5f, 1e-6f);
    // Looping wraps at the duration: 3.25 s plays as 0.25 s.
    animateScene(s, 3.25f, true);
    EXPECT_NEAR(s.nodes[0].weights[0], 0.25f, 1e-6f);

    GltfBuilder step = base;
    animateWeights(step, {0, 1, 3}, {0, 1, 1, 0, 0.5f, 0.5f}, "STEP");
    s = importBuilder(step);
    animateScene(s, 0.99f, false);
    EXPECT_EQ(s.nodes[0].weights, (std::vector<float>{0.0f, 1.0f}));
    animateScene(s, 1.0f, false);
    EXPECT_EQ(s.nodes[0].weights, (std::vector<float>{1.0f, 0.0f}));
    animateScene(s, 2.9f, false);
    EXPECT_EQ(s.nodes[0].weights, (std::vector<float>{1.0f, 0.0f}));

    // CUBICSPLINE, per key: in-tangents (2), values (2), out-tangents (2). Hermite with
    // tangents scaled by the key interval: between key 1 (value 1, out-tangent 2) and key 2
    // (value 0, in-tangent -1), dt = 2; at u = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5,
    // h11 = -0.125, so w0 = 0.5 * 1 + 0.125 * 2 * 2 + 0.5 * 0 - 0.125 * 2 * -1 = 1.25.
    GltfBuilder cubic = base;
    animateWeights(cubic, {0, 1, 3},
                   {0, 0, /**/ 0, 1, /**/ 0, 0,      // key 0
                    0, 0, /**/ 1, 0, /**/ 2, 0,      // key 1
                    -1, 0, /**/ 0, 0.5f, /**/ 0, 0}, // key 2
                   "CUBICSPLINE");
    s = importBuilder(cubic);
    animateScene(s, 2.0f, false);
    EXPECT_NEAR(s.nodes[0].weights[0], 1.25f, 1e-5f);
    // w1 between 0 and 0.5 with zero tangents: the smooth step's midpoint.
    EXPECT_NEAR(s.nodes[0].weights[1], 0.25f, 1e-5f);
    animateScene(s, 1.0f, false);
    EXPECT_NEAR(s.nodes[0].weights[0], 1.0f, 1e-6f);
    EXPECT_NEAR(s.nodes[0].weights[1], 0.0f, 1e-6f);
}

TEST(GltfMorph, WeightsOfANodeWithoutTargetsAreSkippedWithAWarning) {
    std::vector<std::string> warnings;
    setLogSink([&](LogLevel level, std::string_view m) {
        if (level == LogLevel::Warning) {
            warnings.emplace_back(m);
        }
    });
    GltfBuilder b = morphedQuad(0.0f);
    b.addRootNode({{"name", "empty"}});
    const int in = b.addFloats({0, 1}, "SCALAR");
    const int out = b.addFloats({0, 1}, "SCALAR");
    b.add("animations",
          {{"samplers", {{{"input", in}, {"output", out}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "weights"}}}}}}});
    Scene s = importBuilder(b);
    setLogSink({});
    EXPECT_TRUE(s.animations[0].channels.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("which has no morph targets; skipped"), std::string::npos)
        << warnings[0];
}

} // namespace
} // namespace cliphud::test
