// The wet road at night (assets/scenes/night_road.gltf, from scripts/make_road_scenes.cpp) as
// cliphud imports it from the embedded copy: the wet road's traffic and tracked objects, a dim
// moon for the sun, street lamps pointing down on both sides, two headlights on every moving
// vehicle that move and turn with it, red emissive tail lights, a dark sky, bloom asked for,
// and a driven camera on the day drive's keys. More than 16 lights, as a street at night has.

#include "assets/embedded_assets.h"
#include "render/path/camera_path.h"
#include "render/path/default_drive.h"
#include "render/path/scene_camera_path.h"
#include "render/scene/animation.h"
#include "render/scene/road_scenes.h"
#include "tests/support/log_capture.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>
#include <string>

namespace cliphud::test {
namespace {

int nodeNamed(const Scene& s, const std::string& name) {
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        if (s.nodes[i].name == name) {
            return int(i);
        }
    }
    ADD_FAILURE() << "no node '" << name << "'";
    return 0;
}

const Light& lightNamed(const Scene& s, const std::string& name) {
    for (const Light& l : s.lights) {
        if (l.name == name) {
            return l;
        }
    }
    ADD_FAILURE() << "no light '" << name << "'";
    return s.lights.front();
}

// Where a light is and the way it points (its node's -Z), in world space.
glm::vec3 lightPosition(const Scene& s, const Light& l) {
    return glm::vec3(s.nodes[std::size_t(l.node)].world[3]);
}
glm::vec3 lightDirection(const Scene& s, const Light& l) {
    return glm::normalize(-glm::vec3(s.nodes[std::size_t(l.node)].world[2]));
}

TEST(NightRoad, LoadsStrictlyWithoutWarnings) {
    LogCapture log;
    GltfSource source = roadSceneSource(RoadScene::Night);
    source.strict = true;
    EXPECT_NO_THROW(importGltf(source));
    EXPECT_TRUE(log.warnings.empty()) << log.warnings.front();
}

TEST(NightRoad, IsTheWetRoadsTrafficAtNight) {
    const Scene night = nightRoadScene();
    const Scene wet = wetRoadScene();
    std::multiset<std::string> nightTracks;
    std::multiset<std::string> wetTracks;
    for (const Node& n : night.nodes) {
        if (n.track) {
            nightTracks.insert(n.track->label + "/" + n.track->kind);
        }
    }
    for (const Node& n : wet.nodes) {
        if (n.track) {
            wetTracks.insert(n.track->label + "/" + n.track->kind);
        }
    }
    EXPECT_EQ(nightTracks, wetTracks);
    EXPECT_TRUE(night.bloom);
    EXPECT_LT(std::max({night.skyZenith.r, night.skyZenith.g, night.skyZenith.b}), 0.01f);
    EXPECT_LT(std::max({night.skyHorizon.r, night.skyHorizon.g, night.skyHorizon.b}), 0.03f);
    ASSERT_FALSE(night.animations.empty());
    EXPECT_EQ(night.animations[0].name, "traffic");
    EXPECT_EQ(night.animations[0].channels.size(), wet.animations[0].channels.size());
}

TEST(NightRoad, LampsMoonAndHeadlights) {
    Scene s = nightRoadScene();
    int directional = 0;
    int lamps = 0;
    int headlights = 0;
    for (const Light& l : s.lights) {
        ASSERT_GE(l.node, 0) << l.name;
        if (l.type == Light::Type::Directional) {
            ++directional;
            EXPECT_LT(l.intensity, 0.5f) << "the moon is dim";
            continue;
        }
        EXPECT_EQ(l.type, Light::Type::Spot) << l.name;
        EXPECT_GT(l.range, 0.0f) << l.name;
        if (l.name.rfind("street lamp", 0) == 0) {
            ++lamps;
            EXPECT_LT(lightDirection(s, l).y, -0.85f) << l.name << " points down";
            EXPECT_GT(lightPosition(s, l).y, 6.0f) << l.name;
            EXPECT_GT(l.colour.r, l.colour.b) << l.name << " is warm";
        } else {
            EXPECT_NE(l.name.find("headlight"), std::string::npos) << l.name;
            ++headlights;
        }
    }
    EXPECT_EQ(directional, 1);
    EXPECT_EQ(lamps, 28);
    EXPECT_EQ(headlights, 6);
    EXPECT_GT(s.lights.size(), 16u);
    // Lamps on both sides of the road.
    int left = 0;
    for (const Light& l : s.lights) {
        left += l.name.rfind("street lamp", 0) == 0 && lightPosition(s, l).x < 0.0f;
    }
    EXPECT_EQ(left, 14);
}

TEST(NightRoad, HeadlightsMoveAndTurnWithTheirVehicles) {
    Scene s = nightRoadScene();
    for (float t : {0.0f, 7.5f}) {
        animateScene(s, t);
        SCOPED_TRACE(t);
        const glm::vec3 red = glm::vec3(s.nodes[std::size_t(nodeNamed(s, "car red"))].world[3]);
        const glm::vec3 blue = glm::vec3(s.nodes[std::size_t(nodeNamed(s, "car blue"))].world[3]);
        for (const char* side : {"left", "right"}) {
            const Light& r = lightNamed(s, std::string("car red ") + side + " headlight");
            // Ahead of the red car (it drives to -Z), a little down.
            EXPECT_NEAR(lightPosition(s, r).z, red.z - 2.25f, 0.05f);
            EXPECT_LT(lightDirection(s, r).z, -0.99f);
            EXPECT_LT(lightDirection(s, r).y, 0.0f);
            const Light& b = lightNamed(s, std::string("car blue ") + side + " headlight");
            // The oncoming car drives to +Z: its lights lead it that way.
            EXPECT_NEAR(lightPosition(s, b).z, blue.z + 2.15f, 0.05f);
            EXPECT_GT(lightDirection(s, b).z, 0.99f);
        }
    }
}

TEST(NightRoad, TailLightsAndWindowsGlow) {
    const Scene s = nightRoadScene();
    bool tail = false;
    bool window = false;
    for (const Material& m : s.materials) {
        const glm::vec3 e = m.emissive * m.emissiveStrength;
        if (m.name == "tail light") {
            tail = true;
            EXPECT_GT(e.r, 5.0f);
            EXPECT_LT(e.g, e.r * 0.1f);
        }
        if (m.name.rfind("lit window", 0) == 0) {
            window = true;
            EXPECT_GT(std::max({e.r, e.g, e.b}), 1.0f) << m.name;
        }
    }
    EXPECT_TRUE(tail);
    EXPECT_TRUE(window);
    int tailNodes = 0;
    for (const Node& n : s.nodes) {
        tailNodes += n.name.find("tail lights") != std::string::npos && n.parent >= 0;
    }
    EXPECT_EQ(tailNodes, 3);
}

TEST(NightRoad, LightsAskForShadowsInTheirExtras) {
    const EmbeddedAsset* file = findEmbeddedAsset("scenes/night_road.gltf");
    ASSERT_NE(file, nullptr);
    const auto doc = nlohmann::json::parse(file->data, file->data + file->size);
    int casting = 0;
    int headlightsCasting = 0;
    for (const auto& l : doc["extensions"]["KHR_lights_punctual"]["lights"]) {
        const bool casts = l.contains("extras") && l["extras"]["cliphud"]["castShadows"] == true;
        casting += casts;
        headlightsCasting +=
            casts && l["name"].get<std::string>().find("headlight") != std::string::npos;
    }
    EXPECT_EQ(headlightsCasting, 6);
    EXPECT_EQ(casting, 6 + 14); // every headlight, every other lamp
}

TEST(NightRoad, TheNightDriveIsTheDayDrivesKeys) {
    const Scene s = nightRoadScene();
    EXPECT_EQ(firstAnimatedCamera(s), 1);
    EXPECT_EQ(s.cameras[1].name, "night drive");
    const std::optional<CameraPath> night = pathFromSceneCamera(s, 1);
    ASSERT_TRUE(night.has_value());
    const PathEvaluator drive(night.value());
    const PathEvaluator day(defaultDrivePath());
    for (double t : {0.0, 4.0, 8.0, 9.5, 12.0, 17.0}) {
        const glm::dvec3 a = drive.at(t).eye;
        const glm::dvec3 b = day.at(t).eye;
        EXPECT_NEAR(glm::distance(a, b), 0.0, 0.05) << t;
    }
}

} // namespace
} // namespace cliphud::test
