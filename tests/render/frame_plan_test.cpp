// Which passes a frame calls for: each setting toggled adds or removes exactly the passes
// expected, and scene content decides SSR and the overlay.

#include "render/frame_plan.h"
#include "render/settings.h"
#include "render/scene/road_scenes.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace cliphud::test {
namespace {

std::set<std::string> running(const FramePlan& plan) {
    std::set<std::string> names;
    for (const PassDecision& d : plan.decisions) {
        if (d.runs) {
            names.insert(d.pass);
        }
    }
    return names;
}

Scene sceneWithRoughness(float roughness) {
    Scene s;
    Material m;
    m.name = "road";
    m.roughness = roughness;
    s.materials.push_back(m);
    Mesh mesh;
    Primitive p;
    p.material = 0;
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    Node n;
    n.mesh = 0;
    s.nodes.push_back(n);
    return s;
}

// A first frame (no environment prefiltered yet) filters the built-in sky once; the sun (the
// built-in one of a scene without lights) casts shadows by default.
const std::set<std::string> kBase{"env-prefilter", "shadow-cascades", "forward", "tonemap",
                                  "present"};
// The default SSR: Hi-Z at half resolution, each pixel's hit resolved in the composite.
const std::set<std::string> kDefaultSsr{"hiz-build", "ssr-trace", "ssr-composite"};

TEST(FramePlan, MatteSceneRunsNoSsr) {
    Settings settings;
    FramePlan plan = planFrame(sceneWithRoughness(0.9f), settings.options(), nullptr, 0);
    EXPECT_EQ(running(plan), kBase);
    EXPECT_FALSE(plan.ssr);
    EXPECT_NE(plan.reason("ssr-composite").find("no used material is reflective"),
              std::string::npos);
    EXPECT_EQ(plan.decisions.size(), 23u) << "every pass is named, running or not";
}

TEST(FramePlan, WetSceneRunsSsrAndSaysWhy) {
    Settings settings;
    FramePlan plan = planFrame(sceneWithRoughness(0.1f), settings.options(), nullptr, 0);
    std::set<std::string> expected = kBase;
    expected.insert(kDefaultSsr.begin(), kDefaultSsr.end());
    EXPECT_EQ(running(plan), expected);
    EXPECT_NE(plan.reason("ssr-composite").find("'road'"), std::string::npos)
        << plan.reason("ssr-composite");
}

TEST(FramePlan, EachSettingAddsOrRemovesExactlyItsPass) {
    Scene wet = sceneWithRoughness(0.1f);
    Settings s;
    std::set<std::string> before = running(planFrame(wet, s.options(), nullptr, 3));
    struct Toggle {
        const char* key;
        const char* value;
        std::vector<std::string> passes;
        bool adds;
    } toggles[] = {
        {"render.msaa", "4", {"msaa-resolve"}, true},
        // The scene has no blended material: forward-blend has nothing to draw.
        {"render.shading", "deferred", {"deferred-lighting"}, true},
        {"ssr.enabled", "false", {"hiz-build", "ssr-trace", "ssr-composite"}, false},
        {"ssr.method", "dda", {"hiz-build"}, false},
        {"ssr.method", "planar", {"hiz-build", "ssr-trace"}, false},
        // A debug view shows the reflection apart from the colour: its own target and pass.
        {"ssr.debug", "reflection", {"ssr-resolve"}, true},
        {"ssr.debug", "difference", {"forward-planar", "ssr-resolve"}, true},
        {"ssr.source", "previous", {"ssr-history"}, true},
        // The overlay's depth test goes with it.
        {"overlay.enabled", "false", {"overlay", "overlay-occlusion"}, false},
        {"overlay.occlusion", "show", {"overlay-occlusion"}, false},
        {"ssr.roughnessCutoff", "0.05", {"hiz-build", "ssr-trace", "ssr-composite"}, false},
    };
    for (const Toggle& t : toggles) {
        Settings changed;
        changed.set(t.key, t.value);
        std::set<std::string> after = running(planFrame(wet, changed.options(), nullptr, 3));
        std::set<std::string> expected = before;
        if (std::string(t.value) == "planar") {
            expected.insert("forward-planar"); // the exact mirror render replaces the march
        }
        for (const std::string& pass : t.passes) {
            if (t.adds) {
                expected.insert(pass);
            } else {
                expected.erase(pass);
            }
        }
        EXPECT_EQ(after, expected) << t.key << "=" << t.value;
    }
}

TEST(FramePlan, OverlayOnlyWithTrackedObjects) {
    Settings s;
    EXPECT_FALSE(planFrame(sceneWithRoughness(0.9f), s.options(), nullptr, 0).runs("overlay"));
    EXPECT_TRUE(planFrame(sceneWithRoughness(0.9f), s.options(), nullptr, 2).runs("overlay"));
}

TEST(FramePlan, OnlyVisibleMaterialsCount) {
    Scene wet = sceneWithRoughness(0.1f);
    Settings s;
    std::vector<int> nothingVisible;
    EXPECT_FALSE(planFrame(wet, s.options(), &nothingVisible, 0).ssr);
    std::vector<int> roadVisible{0};
    EXPECT_TRUE(planFrame(wet, s.options(), &roadVisible, 0).ssr);
}

TEST(FramePlan, ExtrasOverrideRoughness) {
    Scene rough = sceneWithRoughness(0.9f);
    rough.materials[0].reflective = true;
    Settings s;
    EXPECT_TRUE(planFrame(rough, s.options(), nullptr, 0).ssr);
    Scene wet = sceneWithRoughness(0.1f);
    wet.materials[0].reflective = false;
    EXPECT_FALSE(planFrame(wet, s.options(), nullptr, 0).ssr);
}

TEST(FramePlan, BuiltInRoadCallsForSsr) {
    Settings s;
    EXPECT_TRUE(planFrame(wetRoadScene(), s.options(), nullptr, 0).ssr);
}

} // namespace
} // namespace cliphud::test
