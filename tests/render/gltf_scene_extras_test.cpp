// Our extras on a glTF scene: {"cliphud": {"sky": {"zenith": [r, g, b], "horizon": [r, g, b]}}}
// sets the sky of the scene imported (the road scenes carry theirs so), each colour optional;
// a wrong value is a one-line error naming the scene and the field, an unknown key a warning.

#include "render/scene/gltf_import.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/import_doc.h"
#include "tests/support/log_capture.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

using nlohmann::json;

json withSky(const json& sky) {
    json doc = triangleGltf();
    doc["scenes"][0]["name"] = "dusk";
    doc["scenes"][0]["extras"] = {{"cliphud", {{"sky", sky}}}, {"author", "someone"}};
    return doc;
}

TEST(GltfSceneExtras, TheSkyComesFromTheSceneImported) {
    Scene s = importJson(withSky({{"zenith", {0.07, 0.13, 0.34}}, {"horizon", {0.6, 0.4, 0.28}}}));
    EXPECT_EQ(s.skyZenith, glm::vec3(0.07f, 0.13f, 0.34f));
    EXPECT_EQ(s.skyHorizon, glm::vec3(0.6f, 0.4f, 0.28f));
}

TEST(GltfSceneExtras, EachColourIsOptionalAndOnlyTheChosenSceneCounts) {
    const Scene defaults;
    Scene zenithOnly = importJson(withSky({{"zenith", {0.0, 0.0, 2.5}}}));
    EXPECT_EQ(zenithOnly.skyZenith, glm::vec3(0.0f, 0.0f, 2.5f)); // HDR is fine
    EXPECT_EQ(zenithOnly.skyHorizon, defaults.skyHorizon);

    json doc = withSky({{"horizon", {1.0, 0.0, 0.0}}});
    doc["scenes"].push_back({{"nodes", json::array()}});
    GltfSource second;
    second.displayName = "two.gltf";
    const std::string text = doc.dump();
    second.bytes.assign(text.begin(), text.end());
    second.scene = 1;
    Scene other = importGltf(second);
    EXPECT_EQ(other.skyHorizon, defaults.skyHorizon);
    second.scene = 0;
    EXPECT_EQ(importGltf(second).skyHorizon, glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(GltfSceneExtras, AWrongSkyIsOneLineNamingTheSceneAndTheField) {
    for (const json& bad : {json{{"zenith", {0.1, 0.2}}}, json{{"zenith", {0.1, -0.2, 0.3}}},
                            json{{"horizon", "blue"}}, json{{"horizon", {0.1, 0.2, 0.3, 1.0}}}}) {
        const std::string field = bad.begin().key();
        expectOneLine(importFailure(withSky(bad), "sky.gltf"), "sky.gltf",
                      {"scene 0 'dusk' extras.cliphud.sky." + field, "3 finite numbers"});
    }
    expectOneLine(importFailure(withSky("dusk"), "sky.gltf"), "sky.gltf",
                  {"scene 0 'dusk' extras.cliphud.sky must be an object"});
}

TEST(GltfSceneExtras, AnUnknownKeyIsAWarning) {
    LogCapture log;
    Scene s = importJson(withSky({{"zenit", {0.0, 0.0, 1.0}}}));
    EXPECT_EQ(s.skyZenith, Scene().skyZenith);
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("extras.cliphud.sky has unknown key 'zenit'"), std::string::npos)
        << log.warnings[0];
}

} // namespace
} // namespace cliphud::test
