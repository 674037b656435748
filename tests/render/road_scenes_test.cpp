// The road scenes as cliphud imports them from the embedded assets/scenes/ files. The numbers
// below are the wet road's as it was first built in code, which the file matched node by node
// and picture by picture when it replaced that code. The dry road is the
// same road with rough asphalt and nothing reflective. The built-in drive is timed against the
// traffic, as its comments say.

#include "render/frame_plan.h"
#include "render/passes/forward_pass.h"
#include "render/path/camera_path.h"
#include "render/path/default_drive.h"
#include "render/scene/animation.h"
#include "render/scene/road_scenes.h"
#include "render/settings.h"
#include "tests/support/log_capture.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cliphud::test {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, const std::string& what,
                float tolerance = 1e-4f) {
    EXPECT_NEAR(a.x, b.x, tolerance) << what;
    EXPECT_NEAR(a.y, b.y, tolerance) << what;
    EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

int nodeNamed(const Scene& s, const std::string& name) {
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        if (s.nodes[i].name == name) {
            return int(i);
        }
    }
    ADD_FAILURE() << "no node '" << name << "'";
    return 0;
}

glm::vec3 positionOf(const Scene& s, const std::string& name) {
    return glm::vec3(s.nodes[std::size_t(nodeNamed(s, name))].world[3]);
}

// What both weathers share: the code scene's road, traffic, camera, sun and sky.
void expectTheRoad(Scene s, const std::string& which) {
    SCOPED_TRACE(which);
    // The code scene's 33 nodes and the sun's, which KHR_lights_punctual places.
    EXPECT_EQ(s.nodes.size(), 34u);
    EXPECT_EQ(s.triangleCount(), 856u);
    EXPECT_EQ(s.materials.size(), 11u);
    expectNear(s.bounds().min, {-400.0f, -0.02f, -600.0f}, "bounds min");
    expectNear(s.bounds().max, {400.0f, 18.0f, 30.0f}, "bounds max");

    std::vector<std::string> labels;
    for (const Node& n : s.nodes) {
        if (n.track) {
            labels.push_back(n.track->label + "/" + n.track->kind + "/" +
                             std::to_string(n.track->priority));
        }
    }
    EXPECT_EQ(labels, (std::vector<std::string>{"Car 12/vehicle/2", "Oncoming 7/vehicle/1",
                                                "Van 3/vehicle/1", "Debris/hazard/3",
                                                "Exit 4/waypoint/2"}));

    ASSERT_EQ(s.animations.size(), 1u);
    EXPECT_EQ(s.animations[0].name, "traffic");
    EXPECT_EQ(s.animationDuration(), 20.0f);
    EXPECT_EQ(s.animations[0].channels.size(), 3u);
    // 12, 11 and 2 m/s, the oncoming car facing +Z.
    for (float t : {0.0f, 7.9f, 19.5f}) {
        animateScene(s, t);
        expectNear(positionOf(s, "car red"), {1.9f, 0.0f, -22.0f - 12.0f * t}, "car red");
        expectNear(positionOf(s, "car blue"), {-1.9f, 0.0f, -160.0f + 11.0f * t}, "car blue");
        expectNear(positionOf(s, "van white"), {1.9f, 0.0f, -75.0f - 2.0f * t}, "van white");
    }
    const glm::mat4& blue = s.nodes[std::size_t(nodeNamed(s, "car blue"))].world;
    expectNear(glm::vec3(blue[2]), {0.0f, 0.0f, -1.0f}, "oncoming car turned round");

    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_NEAR(s.cameras[0].yfov, glm::radians(55.0f), 1e-6f);
    EXPECT_EQ(s.cameras[0].zNear, 0.1f);
    EXPECT_EQ(s.cameras[0].zFar, 1000.0f);
    const Camera c = defaultCamera(s, 16.0f / 9.0f);
    expectNear(c.eye, {1.9f, 1.5f, 6.0f}, "driver's eye");
    expectNear(glm::normalize(c.target - c.eye),
               glm::normalize(glm::vec3(0.8f, 0.6f, -60.0f) - glm::vec3(1.9f, 1.5f, 6.0f)),
               "driver looks down the road");

    const SkyParameters sky = skyParameters(s);
    EXPECT_EQ(sky.zenith, glm::vec3(0.07f, 0.13f, 0.34f));
    EXPECT_EQ(sky.horizon, glm::vec3(0.6f, 0.4f, 0.28f));
    expectNear(sky.sunDirection, glm::normalize(glm::vec3(0.25f, -0.35f, 1.0f)), "sun", 1e-5f);
    EXPECT_EQ(sky.sunRadiance, glm::vec3(1.0f, 0.78f, 0.55f) * 3.0f);
}

TEST(RoadScenes, BothAreTheRoadTheCodeSceneWas) {
    expectTheRoad(wetRoadScene(), "wet");
    expectTheRoad(dryRoadScene(), "dry");
}

TEST(RoadScenes, TheWetRoadReflectsAndTheDryRoadDoesNot) {
    Settings settings;
    const Scene wet = wetRoadScene();
    const Scene dry = dryRoadScene();
    EXPECT_TRUE(planFrame(wet, settings.options(), nullptr, 0).ssr);
    EXPECT_FALSE(planFrame(dry, settings.options(), nullptr, 0).ssr);
    for (const Material& m : dry.materials) {
        EXPECT_FALSE(materialReflects(m, settings.options().ssr.roughnessCutoff)) << m.name;
    }
    // Only the asphalt and the glass's reflective flag differ.
    ASSERT_EQ(wet.materials.size(), dry.materials.size());
    for (std::size_t i = 0; i < wet.materials.size(); ++i) {
        const Material& w = wet.materials[i];
        const Material& d = dry.materials[i];
        if (w.name == "wet asphalt") {
            EXPECT_EQ(d.name, "dry asphalt");
            EXPECT_LT(w.roughness, 0.3f);
            EXPECT_GT(d.roughness, 0.8f);
            continue;
        }
        EXPECT_EQ(w.name, d.name);
        EXPECT_EQ(w.baseColor, d.baseColor) << w.name;
        EXPECT_EQ(w.roughness, d.roughness) << w.name;
        EXPECT_EQ(w.reflective, std::nullopt) << w.name;
        EXPECT_EQ(d.reflective,
                  w.name == "car glass (transmission)" ? std::optional<bool>(false) : std::nullopt)
            << w.name;
    }
}

TEST(RoadScenes, TheBuiltInScenesWarnOfNothing) {
    LogCapture log;
    for (RoadScene which : {RoadScene::Wet, RoadScene::Dry}) {
        GltfSource source = roadSceneSource(which);
        source.strict = true;
        EXPECT_NO_THROW(importGltf(source));
    }
    EXPECT_TRUE(log.warnings.empty()) << log.warnings.front();
}

TEST(RoadScenes, TheBuiltInDriveKeepsTimeWithTheTraffic) {
    Scene s = wetRoadScene();
    const PathEvaluator drive(defaultDrivePath());
    EXPECT_EQ(drive.end() - drive.start(), double(s.animationDuration()));
    auto at = [&](double t) {
        animateScene(s, float(t));
        return glm::vec3(drive.at(t).eye);
    };
    // The oncoming car meets us near z = -73 at t = 7.9 s, in the other lane.
    glm::vec3 eye = at(7.9);
    glm::vec3 oncoming = positionOf(s, "car blue");
    EXPECT_NEAR(eye.z, -73.0f, 1.5f);
    EXPECT_NEAR(oncoming.z, eye.z, 1.5f);
    EXPECT_LT(oncoming.x, 0.0f);
    EXPECT_GT(eye.x, 0.0f);
    // The red car stays ahead in our lane until we leave it.
    for (double t : {0.0, 4.0, 8.0}) {
        eye = at(t);
        EXPECT_LT(positionOf(s, "car red").z, eye.z - 20.0f) << t;
    }
    // Out round the van: beside it in the other lane at 9.5 s, past it and back by 12 s.
    eye = at(9.5);
    EXPECT_LT(eye.x, 0.0f);
    EXPECT_NEAR(positionOf(s, "van white").z, eye.z, 8.0f);
    eye = at(12.0);
    EXPECT_GT(eye.x, 0.0f);
    EXPECT_GT(positionOf(s, "van white").z, eye.z + 10.0f);
}

} // namespace
} // namespace cliphud::test
