// MSFT_lod: a node's `ids` become one object's levels of detail, the level nodes standing under
// the finest level's parent; MSFT_screencoverage gives the thresholds; malformed uses fall back
// to the finest level with one warning naming the node. Each frame draws one level per object
// (per instance of an instanced one) from its bounding sphere's screen coverage, nothing below
// the last threshold, always the finest with render.lod=off; triangle and instance counts are
// the finest levels'.

#include "render/log.h"
#include "render/scene/gltf_import.h"
#include "render/scene/lod_selection.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/log_capture.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

using nlohmann::json;

GltfSource sourceOf(const json& doc) {
    GltfSource s;
    s.displayName = "lod.gltf";
    const std::string text = doc.dump();
    s.bytes.assign(text.begin(), text.end());
    return s;
}

// A root "street" node (moved up 2) holding "car" (mesh 0: one triangle) whose MSFT_lod names
// nodes 2 and 3 ("car lod1" with mesh 1 of two triangles, "car lod2" with mesh 2 of one), which
// are in no scene; coverage thresholds `coverage` unless null.
json carDoc(GltfBuilder& b, const json& coverage = {0.5, 0.1}) {
    const int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
    const int one =
        b.addMesh({{"attributes", {{"POSITION", pos}}}, {"indices", b.addIndices({0, 1, 2})}});
    const int two = b.addMesh(
        {{"attributes", {{"POSITION", pos}}}, {"indices", b.addIndices({0, 1, 2, 1, 3, 2})}});
    const int three =
        b.addMesh({{"attributes", {{"POSITION", pos}}}, {"indices", b.addIndices({0, 1, 3})}});
    json car{{"name", "car"}, {"mesh", one}, {"extensions", {{"MSFT_lod", {{"ids", {2, 3}}}}}}};
    if (!coverage.is_null()) {
        car["extras"] = {{"MSFT_screencoverage", coverage}};
    }
    b.addRootNode({{"name", "street"}, {"translation", {0, 2, 0}}, {"children", {1}}});
    b.add("nodes", car);
    b.add("nodes", {{"name", "car lod1"}, {"mesh", two}, {"translation", {0, 0, 0}}});
    b.add("nodes", {{"name", "car lod2"}, {"mesh", three}});
    b.doc()["extensionsUsed"] = {"MSFT_lod"};
    return b.gltf();
}

int nodeNamed(const Scene& s, const std::string& name) {
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        if (s.nodes[i].name == name) {
            return int(i);
        }
    }
    return -1;
}

TEST(LodImport, TheLevelsBecomeOneObjectUnderTheFinestLevelsParent) {
    LogCapture log;
    GltfBuilder b;
    const Scene s = importGltf(sourceOf(carDoc(b)));
    EXPECT_TRUE(log.warnings.empty()) << log.warnings[0];
    ASSERT_EQ(s.lodGroups.size(), 1u);
    const LodGroup& g = s.lodGroups[0];
    const int street = nodeNamed(s, "street");
    ASSERT_EQ(g.levels.size(), 3u);
    EXPECT_EQ(g.levels[0], nodeNamed(s, "car"));
    EXPECT_EQ(g.levels[1], nodeNamed(s, "car lod1"));
    EXPECT_EQ(g.levels[2], nodeNamed(s, "car lod2"));
    EXPECT_EQ(g.coverage, (std::vector<float>{0.5f, 0.1f}));
    for (int k = 0; k < 3; ++k) {
        const Node& level = s.nodes[std::size_t(g.levels[std::size_t(k)])];
        EXPECT_EQ(level.parent, street) << k;
        EXPECT_EQ(level.lodGroup, 0) << k;
        EXPECT_EQ(level.lodLevel, k) << k;
        EXPECT_FLOAT_EQ(level.world[3][1], 2.0f) << "level " << k << " stands where the car does";
    }
    EXPECT_EQ(s.nodes[std::size_t(street)].lodGroup, -1);
    // Counts are the finest level's: one triangle, not 1 + 2 + 1.
    EXPECT_EQ(s.triangleCount(), 1u);
}

TEST(LodImport, InstancedLevelsTakeTheFinestLevelsInstances) {
    GltfBuilder b;
    json doc = carDoc(b);
    const int t = b.addFloats({0, 0, 0, 5, 0, 0, 10, 0, 0}, "VEC3");
    doc = b.gltf();
    doc["nodes"][1]["extensions"]["EXT_mesh_gpu_instancing"] = {
        {"attributes", {{"TRANSLATION", t}}}};
    doc["extensionsUsed"] = {"MSFT_lod", "EXT_mesh_gpu_instancing"};
    const Scene s = importGltf(sourceOf(doc));
    ASSERT_EQ(s.lodGroups.size(), 1u);
    for (int level : s.lodGroups[0].levels) {
        ASSERT_EQ(s.nodes[std::size_t(level)].instances.size(), 3u) << level;
        EXPECT_FLOAT_EQ(s.nodes[std::size_t(level)].instances[2][3][0], 10.0f);
    }
    EXPECT_EQ(s.instanceCount(), 3u);
    EXPECT_EQ(s.instancedNodeCount(), 1u);
    EXPECT_EQ(s.triangleCount(), 3u);
}

TEST(LodImport, WithoutCoverageTheObjectKeepsItsLevelsAndHasNoHint) {
    GltfBuilder b;
    const Scene s = importGltf(sourceOf(carDoc(b, nullptr)));
    ASSERT_EQ(s.lodGroups.size(), 1u);
    EXPECT_EQ(s.lodGroups[0].levels.size(), 3u);
    EXPECT_TRUE(s.lodGroups[0].coverage.empty());
    EXPECT_EQ(LodSelection::levelFor(s.lodGroups[0], 0.0f), 0);
}

// A malformed use: one warning naming the node and the problem, the finest level alone drawn.
void expectFallback(const json& doc, const std::string& problem) {
    LogCapture log;
    const Scene s = importGltf(sourceOf(doc));
    ASSERT_EQ(log.warnings.size(), 1u) << problem;
    EXPECT_NE(log.warnings[0].find("'car'"), std::string::npos) << log.warnings[0];
    EXPECT_NE(log.warnings[0].find(problem), std::string::npos) << log.warnings[0];
    EXPECT_NE(log.warnings[0].find("drawn at its finest level"), std::string::npos)
        << log.warnings[0];
    EXPECT_EQ(log.warnings[0].find('\n'), std::string::npos);
    for (const LodGroup& g : s.lodGroups) {
        EXPECT_EQ(g.levels.size(), 1u) << problem;
    }
    const int car = nodeNamed(s, "car");
    ASSERT_GE(car, 0);
    LodSelection lod;
    EXPECT_TRUE(lod.drawn(s, car));
}

TEST(LodImport, MalformedUsesFallBackToTheFinestLevelWithAWarning) {
    {
        GltfBuilder b;
        json doc = carDoc(b);
        doc["nodes"][1]["extensions"]["MSFT_lod"] = {{"ids", 2}};
        expectFallback(doc, "without an ids array");
    }
    {
        GltfBuilder b;
        json doc = carDoc(b);
        doc["nodes"][1]["extensions"]["MSFT_lod"]["ids"] = {2, 42};
        expectFallback(doc, "level 2 that is not a node");
    }
    {
        GltfBuilder b;
        json doc = carDoc(b);
        doc["nodes"][1]["extensions"]["MSFT_lod"]["ids"] = {2, 2};
        expectFallback(doc, "reaches one node twice through its levels");
    }
    {
        GltfBuilder b;
        json doc = carDoc(b);
        doc["nodes"][2]["children"] = {3}; // level 2 is also below level 1
        expectFallback(doc, "reaches one node twice through its levels");
    }
    {
        GltfBuilder b;
        json doc = carDoc(b);
        doc["nodes"][3]["children"] = {0}; // below level 2 hangs the scene's own root
        expectFallback(doc, "also part of the scene");
    }
    {
        GltfBuilder b;
        json doc = carDoc(b);
        doc["nodes"][0]["children"] = {1, 3}; // "car lod2" is in the scene too
        expectFallback(doc, "also part of the scene");
    }
    {
        GltfBuilder b;
        json doc = carDoc(b);
        doc["nodes"][1]["extensions"]["MSFT_lod"]["ids"] = {0};
        expectFallback(doc, "also part of the scene"); // its own parent
    }
    for (const json& coverage : {json{0.1, 0.5}, json{0.5}, json{0.5, 0.2, 0.1, 0.0},
                                 json{0.5, "far"}, json{1.5, 0.1}, json("0.5")}) {
        GltfBuilder b;
        expectFallback(carDoc(b, coverage), "MSFT_screencoverage that is not 2 or 3");
    }
}

TEST(LodImport, ALevelInsideAnotherObjectsLevelIsNotAnObjectOfItsOwn) {
    LogCapture log;
    GltfBuilder b;
    json doc = carDoc(b);
    doc["nodes"][2]["name"] = "car"; // so the warning names it as the helper expects
    doc["nodes"][2]["extensions"]["MSFT_lod"] = {{"ids", {3}}};
    doc["nodes"][1]["extensions"]["MSFT_lod"]["ids"] = {2};
    const Scene s = importGltf(sourceOf(doc));
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("lies inside another object's level of detail"),
              std::string::npos)
        << log.warnings[0];
    ASSERT_EQ(s.lodGroups.size(), 1u);
    EXPECT_EQ(s.lodGroups[0].levels.size(), 2u);
}

TEST(LodImport, ACoarserLevelsLightsCamerasAndTracksAreTheFinestLevels) {
    LogCapture log;
    GltfBuilder b;
    json doc = carDoc(b);
    doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 5}}};
    doc["extensionsUsed"].push_back("KHR_lights_punctual");
    doc["nodes"][2]["extensions"]["KHR_lights_punctual"] = {{"light", 0}};
    doc["nodes"][2]["extras"] = {{"cliphud", {{"track", {{"label", "Car"}}}}}};
    const Scene s = importGltf(sourceOf(doc));
    const Node& lod1 = s.nodes[std::size_t(nodeNamed(s, "car lod1"))];
    EXPECT_EQ(lod1.light, -1);
    EXPECT_FALSE(lod1.track);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].node, -1); // placed by no node that is drawn as itself
}

TEST(LodImport, LevelsWhoseInstancesMirrorElsewhereFallBack) {
    GltfBuilder b;
    json doc = carDoc(b);
    const int upright = b.addFloats({1, 1, 1, 1, 1, 1}, "VEC3");
    const int mirrored = b.addFloats({1, 1, 1, -1, 1, 1}, "VEC3");
    doc = b.gltf();
    doc["nodes"][1]["extensions"]["EXT_mesh_gpu_instancing"] = {
        {"attributes", {{"SCALE", upright}}}};
    doc["nodes"][2]["extensions"]["EXT_mesh_gpu_instancing"] = {
        {"attributes", {{"SCALE", mirrored}}}};
    doc["extensionsUsed"] = {"MSFT_lod", "EXT_mesh_gpu_instancing"};
    expectFallback(doc, "(or mirrorings)");
}

TEST(LodImport, LevelsWithOtherInstanceCountsFallBack) {
    GltfBuilder b;
    json doc = carDoc(b);
    const int three = b.addFloats({0, 0, 0, 5, 0, 0, 10, 0, 0}, "VEC3");
    const int two = b.addFloats({0, 0, 0, 5, 0, 0}, "VEC3");
    doc = b.gltf();
    doc["nodes"][1]["extensions"]["EXT_mesh_gpu_instancing"] = {
        {"attributes", {{"TRANSLATION", three}}}};
    doc["nodes"][3]["extensions"]["EXT_mesh_gpu_instancing"] = {
        {"attributes", {{"TRANSLATION", two}}}};
    doc["extensionsUsed"] = {"MSFT_lod", "EXT_mesh_gpu_instancing"};
    expectFallback(doc, "other EXT_mesh_gpu_instancing counts");
}

// --- Choosing a level ----------------------------------------------------------------------

TEST(LodChoice, CoverageIsTheProjectedSphereOverTheImage) {
    // A 90-degree square view: P00 = P11 = 1, so a unit sphere 10 m away covers pi / 400.
    const glm::mat4 p = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
    EXPECT_NEAR(LodSelection::coverage({0, 0, -10}, 1.0f, p), 3.14159265f / 400.0f, 1e-6f);
    // Off the axis at the same distance: the same (a sphere's area, not its footprint).
    EXPECT_NEAR(LodSelection::coverage({6, 0, -8}, 1.0f, p), 3.14159265f / 400.0f, 1e-6f);
    // Twice as wide an image (P00 halves): half the share of it.
    const glm::mat4 wide = glm::perspective(glm::radians(90.0f), 2.0f, 0.1f, 100.0f);
    EXPECT_NEAR(LodSelection::coverage({0, 0, -10}, 1.0f, wide), 3.14159265f / 800.0f, 1e-6f);
    // The eye inside the sphere: all of it; just outside, the formula.
    EXPECT_EQ(LodSelection::coverage({0, 0, -0.5f}, 1.0f, p), 1.0f);
    EXPECT_NEAR(LodSelection::coverage({0, 0, -1.1f}, 1.0f, p), 3.14159265f / 4.84f, 1e-6f);
    // Orthographic: the distance does not count. A 20 m tall view: unit sphere, pi / 400.
    const glm::mat4 o = glm::ortho(-10.0f, 10.0f, -10.0f, 10.0f, 0.1f, 100.0f);
    EXPECT_NEAR(LodSelection::coverage({0, 0, -50}, 1.0f, o), 3.14159265f / 400.0f, 1e-6f);
    EXPECT_NEAR(LodSelection::coverage({0, 0, -5}, 1.0f, o), 3.14159265f / 400.0f, 1e-6f);
}

TEST(LodChoice, TheFinestLevelWhoseThresholdIsReached) {
    LodGroup g;
    g.levels = {0, 1, 2};
    g.coverage = {0.5f, 0.2f, 0.01f}; // the extension's own example
    EXPECT_EQ(LodSelection::levelFor(g, 1.0f), 0);
    EXPECT_EQ(LodSelection::levelFor(g, 0.5f), 0);
    EXPECT_EQ(LodSelection::levelFor(g, 0.3f), 1);
    EXPECT_EQ(LodSelection::levelFor(g, 0.2f), 1);
    EXPECT_EQ(LodSelection::levelFor(g, 0.05f), 2);
    EXPECT_EQ(LodSelection::levelFor(g, 0.005f), -1); // below the last: nothing
    EXPECT_EQ(LodSelection::levelFor(g, 0.0f), -1);
    g.coverage = {0.5f, 0.2f}; // one fewer: the coarsest stays however small
    EXPECT_EQ(LodSelection::levelFor(g, 0.0f), 2);
    EXPECT_EQ(LodSelection::levelFor(g, 0.3f), 1);
}

// --- Drawing -------------------------------------------------------------------------------

class Lod : public GlTest {};

constexpr int kSize = 64;

// Three levels of the 2 x 2 quad (gl_test.h), red, green and blue, as one object: level 0 on
// node 0, the others on nodes of their own that stand in its place.
Scene levelledQuads(const std::vector<float>& coverage) {
    Scene s;
    const glm::vec4 colours[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    LodGroup g;
    for (int k = 0; k < 3; ++k) {
        Scene q = quadScene(glm::vec3(1.0f), colours[k]);
        s.meshes.push_back(q.meshes[0]);
        Node n = q.nodes[0];
        n.name = "level " + std::to_string(k);
        n.mesh = k;
        n.lodGroup = 0;
        n.lodLevel = k;
        s.nodes.push_back(n);
        g.levels.push_back(k);
    }
    g.coverage = coverage;
    s.lodGroups.push_back(g);
    s.updateWorldTransforms();
    return s;
}

struct Frame {
    std::vector<float> pixels;
    glm::mat4 viewProj{1.0f};
    FrameStats stats;

    glm::vec3 at(const glm::vec3& world) const {
        const glm::vec4 clip = viewProj * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        const int x = std::clamp(int((ndc.x * 0.5f + 0.5f) * float(kSize)), 0, kSize - 1);
        const int y = std::clamp(int((ndc.y * 0.5f + 0.5f) * float(kSize)), 0, kSize - 1);
        const std::size_t i = (std::size_t(y) * std::size_t(kSize) + std::size_t(x)) * 4;
        return glm::vec3(pixels[i], pixels[i + 1], pixels[i + 2]);
    }
};

Frame render(Scene scene, float distance, const std::string& lod = "true") {
    sharedContext().resize(kSize, kSize);
    auto session = testSession(std::move(scene));
    Camera c;
    c.eye = {0.0f, 0.0f, distance};
    c.target = {0.0f, 0.0f, 0.0f};
    c.zFar = 1000.0f;
    Settings s;
    s.set("render.lod", lod);
    s.set("ssr.enabled", "false");
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    return {rb["hdr colour"], c.projection(1.0f) * c.view(), session->stats()};
}

// Which level's colour a pixel shows: 0 red, 1 green, 2 blue, -1 none of them.
int levelShown(const glm::vec3& c) {
    const float top = std::max({c.r, c.g, c.b});
    if (top < 0.02f) {
        return -1;
    }
    const int k = c.r == top ? 0 : c.g == top ? 1 : 2;
    const float second = k == 0   ? std::max(c.g, c.b)
                         : k == 1 ? std::max(c.r, c.b)
                                  : std::max(c.r, c.g);
    return second < 0.5f * top ? k : -1;
}

// The coverage of the quad's sphere (radius sqrt 2) from `d` m with the test camera.
float quadCoverage(float d) {
    Camera c;
    const glm::mat4 p = c.projection(1.0f);
    return 3.14159265f * 2.0f * p[0][0] * p[1][1] / (4.0f * d * d);
}

TEST_F(Lod, EachDistanceDrawsOneLevelAndNothingBeyondTheLast) {
    const std::vector<float> thresholds = {quadCoverage(6.0f), quadCoverage(15.0f),
                                           quadCoverage(40.0f)};
    for (const auto& [distance, level] :
         {std::pair{3.0f, 0}, std::pair{10.0f, 1}, std::pair{25.0f, 2}, std::pair{60.0f, -1}}) {
        const Frame f = render(levelledQuads(thresholds), distance);
        if (level < 0) {
            // The centre shows the sky, as with no meshes at all.
            Scene none = levelledQuads(thresholds);
            for (Node& n : none.nodes) {
                n.mesh = -1;
            }
            const Frame sky = render(std::move(none), distance);
            EXPECT_LT(glm::length(f.at({0, 0, 0}) - sky.at({0, 0, 0})), 1e-3f) << distance;
            EXPECT_EQ(f.stats.drawsVisible, 0) << distance;
        } else {
            EXPECT_EQ(levelShown(f.at({0, 0, 0})), level) << "from " << distance << " m";
            EXPECT_EQ(f.stats.drawsVisible, 1) << distance; // one level, not three overlapping
        }
        // render.lod=off: the finest, from anywhere.
        const Frame finest = render(levelledQuads(thresholds), distance, "false");
        EXPECT_EQ(levelShown(finest.at({0, 0, 0})), 0) << distance;
        EXPECT_EQ(finest.stats.drawsVisible, 1) << distance;
    }
}

TEST_F(Lod, WithoutThresholdsTheFinestLevelIsDrawn) {
    const Frame f = render(levelledQuads({}), 60.0f);
    EXPECT_EQ(levelShown(f.at({0, 0, 0})), 0);
}

TEST_F(Lod, EachInstanceChoosesItsOwnLevel) {
    // Three instances of the object along the view axis's side at 4, 12 and 30 m from the eye.
    Scene s = levelledQuads({quadCoverage(6.0f), quadCoverage(15.0f), quadCoverage(40.0f)});
    const std::vector<glm::vec3> at = {{-1.5f, 0, -1}, {0, 0, -9}, {6, 0, -26}};
    std::vector<glm::mat4> instances;
    for (const glm::vec3& p : at) {
        instances.push_back(glm::translate(glm::mat4(1.0f), p));
    }
    for (Node& n : s.nodes) {
        n.instances = instances;
    }
    s.updateInstanceBounds();
    const Frame f = render(s, 3.0f);
    EXPECT_EQ(levelShown(f.at(at[0])), 0);
    EXPECT_EQ(levelShown(f.at(at[1])), 1);
    EXPECT_EQ(levelShown(f.at(at[2])), 2);
    EXPECT_EQ(f.stats.instancesDrawn, 3); // one level of each, three draws of one instance
    EXPECT_EQ(f.stats.drawsVisible, 3);
    // Scaled up 4x, the far instance covers 16x as much: as from 7.4 m, one level finer.
    s.nodes[0].instances[2] = instances[2] * glm::scale(glm::mat4(1.0f), glm::vec3(4.0f));
    s.nodes[2].instances[2] = s.nodes[1].instances[2] = s.nodes[0].instances[2];
    s.updateInstanceBounds();
    const Frame big = render(s, 3.0f);
    EXPECT_EQ(levelShown(big.at(at[2] + glm::vec3(0, 2, 0))), 1);
}

} // namespace
} // namespace cliphud::test
