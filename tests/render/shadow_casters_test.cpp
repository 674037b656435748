// Which lights cast shadows (render/shadows/shadow_casters.h): the file's flag, else the sun by
// default, shadows.lights overriding both; point lights never; a casting light renders only
// with a visible receiver in its volume; and the frame plan's shadow passes follow (a scene
// without a casting light plans none).

#include "render/frame_plan.h"
#include "render/shadows/shadow_casters.h"
#include "render/shadows/shadow_layout.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace cliphud {
namespace {

// A scene with `lights`, each on a node of its own at `at`, pointing straight down.
Scene sceneWith(std::vector<Light> lights, glm::vec3 at = glm::vec3(0.0f, 5.0f, 0.0f)) {
    Scene s;
    for (Light& l : lights) {
        Node n;
        n.translation = at;
        n.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
        n.light = int(s.lights.size());
        l.node = int(s.nodes.size());
        s.nodes.push_back(n);
        s.lights.push_back(l);
    }
    s.updateWorldTransforms();
    return s;
}

Light light(Light::Type type, std::optional<bool> casts = std::nullopt) {
    Light l;
    l.type = type;
    l.name = type == Light::Type::Directional ? "sun"
             : type == Light::Type::Point     ? "bulb"
                                              : "lamp";
    l.range = 10.0f;
    l.castShadows = casts;
    return l;
}

TEST(ShadowCasters, ByDefaultTheSunCastsAndTheOthersDoNot) {
    Scene s = sceneWith(
        {light(Light::Type::Directional), light(Light::Type::Point), light(Light::Type::Spot)});
    ShadowSelection sel = chooseShadowCasters(s, ShadowOptions());
    ASSERT_EQ(sel.lights.size(), 3u);
    EXPECT_TRUE(sel.lights[0].casts);
    EXPECT_EQ(sel.lights[0].why, "the default: the sun casts");
    EXPECT_FALSE(sel.lights[1].casts);
    EXPECT_FALSE(sel.lights[2].casts);
    EXPECT_EQ(sel.lights[2].why, "the default: spot lights cast none");
    EXPECT_EQ(sel.directional(), 1);
    EXPECT_EQ(sel.spots(), 0);
}

TEST(ShadowCasters, TheBuiltInSunCastsInASceneWithoutLights) {
    ShadowSelection sel = chooseShadowCasters(Scene(), ShadowOptions());
    ASSERT_EQ(sel.lights.size(), 1u);
    EXPECT_TRUE(sel.lights[0].casts);
    EXPECT_EQ(sel.lights[0].type, Light::Type::Directional);
    ShadowOptions none;
    none.lights = ShadowLights::None;
    EXPECT_FALSE(chooseShadowCasters(Scene(), none).lights[0].casts);
}

TEST(ShadowCasters, TheFilesFlagWinsOverTheDefault) {
    Scene s = sceneWith({light(Light::Type::Directional, false), light(Light::Type::Spot, true)});
    ShadowSelection sel = chooseShadowCasters(s, ShadowOptions());
    EXPECT_FALSE(sel.lights[0].casts);
    EXPECT_EQ(sel.lights[0].why, "the file's castShadows=false");
    EXPECT_TRUE(sel.lights[1].casts);
    EXPECT_EQ(sel.lights[1].why, "the file's castShadows=true");
}

TEST(ShadowCasters, TheSettingOverridesTheFile) {
    Scene s = sceneWith({light(Light::Type::Directional, false), light(Light::Type::Spot),
                         light(Light::Type::Point, true)});
    ShadowOptions all;
    all.lights = ShadowLights::All;
    ShadowSelection sel = chooseShadowCasters(s, all);
    EXPECT_TRUE(sel.lights[0].casts);
    EXPECT_TRUE(sel.lights[1].casts);
    EXPECT_EQ(sel.lights[1].why, "shadows.lights=all");
    // Point lights have no cube-map shadows: said so, not silently dropped.
    EXPECT_FALSE(sel.lights[2].casts);
    EXPECT_NE(sel.lights[2].why.find("point lights cast none"), std::string::npos);
    ShadowOptions none;
    none.lights = ShadowLights::None;
    for (const ShadowChoice& c : chooseShadowCasters(s, none).lights) {
        EXPECT_FALSE(c.casts);
        EXPECT_EQ(c.why, "shadows.lights=none");
    }
}

Bounds box(glm::vec3 lo, glm::vec3 hi) {
    Bounds b;
    b.add(lo);
    b.add(hi);
    return b;
}

TEST(ShadowCasters, ASpotRendersOnlyWithAVisibleReceiverInItsCone) {
    Scene s = sceneWith({light(Light::Type::Spot, true)});
    const std::vector<GpuLight> lights = packLights(s, LightingOptions());
    ShadowReceivers under;
    under.visible = {box({-1, 0, -1}, {1, 0.1f, 1})}; // under the lamp, 5 m down, range 10
    ShadowSelection sel = chooseShadowCasters(s, ShadowOptions());
    findReceivers(sel, lights, under, ShadowOptions());
    EXPECT_EQ(sel.spots(), 1);
    ShadowReceivers aside;
    aside.visible = {box({20, 0, -1}, {22, 0.1f, 1}), box({-1, 6, -1}, {1, 7, 1})};
    sel = chooseShadowCasters(s, ShadowOptions());
    findReceivers(sel, lights, aside, ShadowOptions());
    EXPECT_EQ(sel.spots(), 0); // beside the cone, and above the lamp (behind it)
    EXPECT_TRUE(sel.lights[0].casts);
    EXPECT_FALSE(sel.lights[0].receivers);
}

TEST(ShadowCasters, TheSunRendersOnlyWithAReceiverWithinTheShadowDistance) {
    Scene s = sceneWith({light(Light::Type::Directional)});
    const std::vector<GpuLight> lights = packLights(s, LightingOptions());
    ShadowOptions o;
    o.distance = 50.0f;
    ShadowReceivers far;
    far.eye = glm::vec3(0.0f);
    far.visible = {box({100, 0, 0}, {101, 1, 1})};
    ShadowSelection sel = chooseShadowCasters(s, o);
    findReceivers(sel, lights, far, o);
    EXPECT_EQ(sel.directional(), 0);
    far.visible.push_back(box({10, 0, 0}, {11, 1, 1}));
    sel = chooseShadowCasters(s, o);
    findReceivers(sel, lights, far, o);
    EXPECT_EQ(sel.directional(), 1);
}

TEST(ShadowCasters, ThePlanHasNoShadowPassWithoutACastingLight) {
    Scene s = sceneWith({light(Light::Type::Point), light(Light::Type::Spot)});
    FramePlan plan = planFrame(s, Options(), nullptr, 0);
    EXPECT_FALSE(plan.runs("shadow-cascades"));
    EXPECT_FALSE(plan.runs("shadow-spots"));
    EXPECT_EQ(plan.reason("shadow-cascades"), "no directional light casts shadows");
    EXPECT_EQ(plan.reason("shadow-spots"), "no spot light casts shadows");

    Scene lit = sceneWith({light(Light::Type::Directional), light(Light::Type::Spot, true)});
    plan = planFrame(lit, Options(), nullptr, 0);
    EXPECT_TRUE(plan.runs("shadow-cascades"));
    EXPECT_TRUE(plan.runs("shadow-spots"));
    Options none;
    none.shadows.lights = ShadowLights::None;
    plan = planFrame(lit, none, nullptr, 0);
    EXPECT_FALSE(plan.runs("shadow-cascades"));
    EXPECT_EQ(plan.reason("shadow-spots"), "shadows.lights=none");
}

// Four 512^2 tiles fit a 1024^2 atlas: the fifth casting spot light (all are as far from the
// eye: the first four in file order win) gets no record (and the log a warning); the sun's
// cascades take the first records, one per cascade.
TEST(ShadowLayout, SpotsBeyondTheAtlasCastNone) {
    std::vector<Light> lights{light(Light::Type::Directional)};
    for (int i = 0; i < 5; ++i) {
        lights.push_back(light(Light::Type::Spot, true));
    }
    Scene s = sceneWith(lights);
    std::vector<GpuLight> packed = packLights(s, LightingOptions());
    ShadowOptions o;
    o.atlasSize = 1024;
    o.spotTileSize = 512;
    o.cascades = 2;
    const ShadowSelection sel = chooseShadowCasters(s, o);
    Camera camera;
    const ShadowLayout layout = layoutShadows(sel, packed, camera, 1.0f, o, s.bounds());
    EXPECT_EQ(layout.layers, 2);
    EXPECT_EQ(layout.spots.size(), 4u);
    EXPECT_EQ(layout.skippedSpots, 1);
    EXPECT_EQ(layout.atlasSize, glm::ivec2(1024, 1024));
    EXPECT_EQ(layout.records.size(), 6u);
    EXPECT_EQ(packed[0].cone.z, 0.0f); // the sun: records 0 and 1
    for (int i = 1; i <= 4; ++i) {
        EXPECT_EQ(packed[std::size_t(i)].cone.z, float(i + 1));
        const GpuShadowRecord& r = layout.records[std::size_t(i + 1)];
        EXPECT_EQ(r.info.x, -1.0f);
        EXPECT_EQ(r.rect.z, 0.5f); // half the atlas per side
    }
    EXPECT_EQ(packed[5].cone.z, -1.0f);
    // Tiles do not overlap.
    for (std::size_t a = 0; a < layout.spots.size(); ++a) {
        for (std::size_t b = a + 1; b < layout.spots.size(); ++b) {
            EXPECT_NE(layout.spots[a].viewport, layout.spots[b].viewport);
        }
    }
}

// More casting spot lights than tiles: the ones nearest the eye get them, whatever their order
// in the file, so a drive along a lamp-lit road keeps the shadows it is passing.
TEST(ShadowLayout, TheNearestSpotsTakeTheTiles) {
    const std::vector<float> metres{40.0f, 5.0f, 30.0f, 10.0f, 20.0f, 50.0f};
    Scene s = sceneWith(std::vector<Light>(metres.size(), light(Light::Type::Spot, true)));
    for (std::size_t i = 0; i < metres.size(); ++i) {
        s.nodes[i].translation = glm::vec3(0.0f, 5.0f, -metres[i]);
    }
    s.updateWorldTransforms();
    std::vector<GpuLight> packed = packLights(s, LightingOptions());
    ShadowOptions o;
    o.atlasSize = 1024;
    o.spotTileSize = 512;
    Camera camera;
    camera.eye = glm::vec3(0.0f, 5.0f, 0.0f);
    const ShadowLayout layout =
        layoutShadows(chooseShadowCasters(s, o), packed, camera, 1.0f, o, s.bounds());
    ASSERT_EQ(layout.spots.size(), 4u);
    EXPECT_EQ(layout.skippedSpots, 2);
    // Tiles in order of distance: 5, 10, 20, 30 m (lights 1, 3, 4, 2); 40 and 50 m cast none.
    const std::vector<int> nearestFirst{1, 3, 4, 2};
    for (std::size_t t = 0; t < nearestFirst.size(); ++t) {
        EXPECT_EQ(layout.spots[t].light, nearestFirst[t]);
        EXPECT_EQ(packed[std::size_t(nearestFirst[t])].cone.z, float(t));
    }
    EXPECT_EQ(packed[0].cone.z, -1.0f);
    EXPECT_EQ(packed[5].cone.z, -1.0f);
}

// The atlas holds the tiles in use, not all shadows.atlasSize allows: one spot light takes one
// tile's texels, three a row of four (columns come in powers of two, then the rows they fill), and
// its records' rects are fractions of that atlas.
TEST(ShadowLayout, TheAtlasHoldsOnlyTheTilesInUse) {
    ShadowOptions o;
    o.atlasSize = 4096;
    o.spotTileSize = 512;
    for (const auto& [count, size] : std::vector<std::pair<int, glm::ivec2>>{
             {1, {512, 512}}, {3, {2048, 512}}, {8, {4096, 512}}, {20, {4096, 1536}}}) {
        Scene s = sceneWith(std::vector<Light>(std::size_t(count), light(Light::Type::Spot, true)));
        std::vector<GpuLight> packed = packLights(s, LightingOptions());
        const ShadowLayout layout =
            layoutShadows(chooseShadowCasters(s, o), packed, Camera(), 1.0f, o, s.bounds());
        EXPECT_EQ(layout.atlasSize, size) << count << " spot lights";
        EXPECT_EQ(int(layout.spots.size()), count);
        EXPECT_EQ(layout.skippedSpots, 0);
        const GpuShadowRecord& last = layout.records.back();
        EXPECT_FLOAT_EQ(last.rect.z, 512.0f / float(size.x));
        EXPECT_FLOAT_EQ(last.rect.w, 512.0f / float(size.y));
        EXPECT_LE(last.rect.x + last.rect.z, 1.0f);
        EXPECT_LE(last.rect.y + last.rect.w, 1.0f);
    }
}

TEST(ShadowLayout, NoCasterNoRecordsNoTextures) {
    Scene s = sceneWith({light(Light::Type::Point), light(Light::Type::Spot)});
    std::vector<GpuLight> packed = packLights(s, LightingOptions());
    const ShadowLayout layout = layoutShadows(chooseShadowCasters(s, ShadowOptions()), packed,
                                              Camera(), 1.0f, ShadowOptions(), s.bounds());
    EXPECT_EQ(layout.layers, 0);
    EXPECT_EQ(layout.atlasSize, glm::ivec2(0));
    EXPECT_TRUE(layout.records.empty());
    for (const GpuLight& g : packed) {
        EXPECT_EQ(g.cone.z, -1.0f);
    }
}

} // namespace
} // namespace cliphud
