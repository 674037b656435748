// The lights as the shaders get them (render/lighting/light_list.h): one per Scene::lights entry
// in its order, unplaced ones switched off, the built-in sun when the scene has none; every point
// and spot light with a finite range (the file's, else where it falls to lights.cutoff, which
// also bounds the error of the cut); no cap on how many light a pixel; and the castShadows flag
// in a light's extras.

#include "render/lighting/light_list.h"
#include "render/scene/gltf_import.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/import_doc.h"
#include "tests/support/log_capture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cliphud::test {
namespace {

using nlohmann::json;

Light pointLight(float intensity, float range = 0.0f) {
    Light l;
    l.type = Light::Type::Point;
    l.intensity = intensity;
    l.range = range;
    return l;
}

TEST(LightList, TheFilesRangeIsKept) {
    EXPECT_FLOAT_EQ(effectiveRange(pointLight(500.0f, 12.0f), 0.01f), 12.0f);
    Light sun;
    sun.type = Light::Type::Directional;
    EXPECT_EQ(effectiveRange(sun, 0.01f), 0.0f);
}

TEST(LightList, ARangelessLightStopsWhereItFallsToTheCutoff) {
    Light l = pointLight(2.0f);
    l.colour = {0.5f, 1.0f, 0.25f}; // the brightest channel decides: 2 cd
    const float cutoff = 0.01f;
    const float r = effectiveRange(l, cutoff);
    EXPECT_NEAR(2.0f / (r * r), cutoff, 1e-6f);
    EXPECT_NEAR(effectiveRange(l, cutoff / 4.0f), 2.0f * r, 1e-3f); // a quarter: twice as far
}

TEST(LightList, TheCutoffIsAlsoTheLargestErrorOfTheWindow) {
    // The shader's window (1 - (d/r)^4) / d^2 against the unbounded 1 / d^2, at every distance
    // from a hair to the range, for a dim and a bright light.
    for (float intensity : {0.5f, 40.0f, 20000.0f}) {
        const float cutoff = 0.01f;
        const float r = effectiveRange(pointLight(intensity), cutoff);
        double worst = 0.0;
        for (int i = 1; i <= 2000; ++i) {
            const double d = r * i / 2000.0;
            const double x = (d * d) / (double(r) * r);
            const double windowed = intensity * std::max(0.0, 1.0 - x * x) / (d * d);
            worst = std::max(worst, intensity / (d * d) - windowed);
        }
        EXPECT_LE(worst, cutoff * 1.0001) << intensity;
        EXPECT_GT(worst, cutoff * 0.99) << intensity; // reached at the range itself
    }
}

TEST(LightList, OnePerSceneLightInOrderWithUnplacedOnesOff) {
    Scene s;
    s.nodes.resize(2);
    s.nodes[1].translation = {1.0f, 2.0f, 3.0f};
    s.updateWorldTransforms();
    Light placed = pointLight(5.0f, 4.0f);
    placed.node = 1;
    Light unplaced = pointLight(5.0f);
    Light spot = pointLight(7.0f);
    spot.type = Light::Type::Spot;
    spot.node = 0;
    spot.innerConeAngle = 0.2f;
    spot.outerConeAngle = 0.6f;
    s.lights = {unplaced, placed, spot};
    const std::vector<GpuLight> g = packLights(s, LightingOptions());
    ASSERT_EQ(g.size(), 3u);
    EXPECT_EQ(g[0].position.w, -1.0f);
    EXPECT_EQ(g[1].position, glm::vec4(1.0f, 2.0f, 3.0f, 1.0f));
    EXPECT_FLOAT_EQ(g[1].direction.w, 4.0f);
    EXPECT_EQ(g[1].radiance, glm::vec4(5.0f, 5.0f, 5.0f, 0.0f));
    EXPECT_EQ(g[2].position.w, 2.0f);
    EXPECT_EQ(glm::vec3(g[2].direction), glm::vec3(0.0f, 0.0f, -1.0f)); // the node's -Z
    EXPECT_GT(g[2].direction.w, 0.0f);
    // Cone: 1 at the inner angle, 0 at the outer.
    EXPECT_NEAR(std::cos(0.2f) * g[2].cone.x + g[2].cone.y, 1.0f, 1e-5f);
    EXPECT_NEAR(std::cos(0.6f) * g[2].cone.x + g[2].cone.y, 0.0f, 1e-5f);
    for (const GpuLight& l : g) {
        EXPECT_EQ(l.cone.z, -1.0f); // no shadow record yet
    }
}

TEST(LightList, ASceneWithoutLightsGetsTheBuiltInSun) {
    Scene s;
    const std::vector<GpuLight> g = packLights(s, LightingOptions());
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].position.w, 0.0f);
    EXPECT_NEAR(glm::length(glm::vec3(g[0].direction)), 1.0f, 1e-6f);
    EXPECT_EQ(glm::vec3(g[0].radiance), s.sun.colour * s.sun.intensity);
}

class LightListRender : public GlTest {};

// A white diffuse quad with `lights` point lights of `each` candela one metre in front of it,
// each with a range of 100 m (so their windows are alike: the test is about the count).
Scene litQuad(int lights, float each) {
    Material m;
    m.metallic = 0.0f;
    Scene s = quadScene(glm::vec3(1.0f), glm::vec4(1.0f), &m);
    for (int i = 0; i < lights; ++i) {
        Node n;
        n.translation = {0.0f, 0.0f, 1.0f};
        n.light = int(s.lights.size());
        Light l = pointLight(each, 100.0f);
        l.node = int(s.nodes.size());
        s.nodes.push_back(n);
        s.lights.push_back(l);
    }
    s.updateWorldTransforms();
    return s;
}

TEST_F(LightListRender, FortyLightsAddUpLikeOneFortyTimesAsBright) {
    // The forward pass once stopped at 16 lights; every light a pixel is in reach of counts.
    const glm::vec4 many = centreColour(litQuad(40, 0.05f));
    const glm::vec4 one = centreColour(litQuad(1, 2.0f));
    ASSERT_GT(one.r, 0.1f);
    EXPECT_NEAR(many.r, one.r, 0.01f * one.r);
    EXPECT_NEAR(many.g, one.g, 0.01f * one.g);
}

TEST(LightExtras, CastShadowsIsReadFromTheLightsExtras) {
    GltfBuilder b;
    b.doc()["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc()["extensions"] = {
        {"KHR_lights_punctual",
         {{"lights",
           {{{"type", "spot"},
             {"spot", json::object()},
             {"extras", {{"cliphud", {{"castShadows", true}}}}}},
            {{"type", "point"}, {"extras", {{"cliphud", {{"castShadows", false}}}}}},
            {{"type", "directional"}, {"extras", {{"author", "someone"}}}}}}}}};
    Scene s = importJson(b.gltf());
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].castShadows, std::optional<bool>(true));
    EXPECT_EQ(s.lights[1].castShadows, std::optional<bool>(false));
    EXPECT_FALSE(s.lights[2].castShadows.has_value());
}

TEST(LightExtras, AWrongCastShadowsIsOneLineNamingTheLight) {
    GltfBuilder b;
    b.doc()["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc()["extensions"] = {{"KHR_lights_punctual",
                              {{"lights",
                                {{{"type", "spot"},
                                  {"name", "lamp"},
                                  {"spot", json::object()},
                                  {"extras", {{"cliphud", {{"castShadows", "yes"}}}}}}}}}}};
    expectOneLine(importFailure(b.gltf(), "lamps.gltf"), "lamps.gltf",
                  {"light 0 'lamp' extras.cliphud.castShadows must be true or false"});
}

} // namespace
} // namespace cliphud::test
