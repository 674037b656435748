// Bloom runs only when the scene or the settings call for it: a scene without bloom in its
// extras plans no bloom pass and allocates no bloom target; bloom.enabled=on, or auto with the
// scene's {"cliphud": {"bloom": true}} (the night road's), runs the pass with its targets;
// bloom.enabled=off wins over the scene. The extras' bloom is true or false, nothing else.

#include "render/frame_plan.h"
#include "render/scene/road_scenes.h"
#include "render/settings.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/import_doc.h"

#include <algorithm>

namespace cliphud::test {
namespace {

using nlohmann::json;

Settings with(const char* value) {
    Settings s;
    s.set("bloom.enabled", value);
    return s;
}

TEST(BloomPlan, OnlyWhenTheSceneOrTheSettingsAskForIt) {
    const Scene wet = wetRoadScene();
    const Scene night = nightRoadScene();
    EXPECT_FALSE(wet.bloom);
    EXPECT_TRUE(night.bloom);

    FramePlan plain = planFrame(wet, Settings().options(), nullptr, 0);
    EXPECT_FALSE(plain.runs("bloom"));
    EXPECT_NE(plain.reason("bloom").find("does not ask"), std::string::npos);

    FramePlan asked = planFrame(night, Settings().options(), nullptr, 0);
    EXPECT_TRUE(asked.runs("bloom"));
    EXPECT_NE(asked.reason("bloom").find("extras"), std::string::npos);

    EXPECT_TRUE(planFrame(wet, with("on").options(), nullptr, 0).runs("bloom"));
    FramePlan off = planFrame(night, with("off").options(), nullptr, 0);
    EXPECT_FALSE(off.runs("bloom"));
    EXPECT_EQ(off.reason("bloom"), "bloom.enabled=off");

    // Between the HDR composite and the tone map.
    auto at = [&](const std::string& pass) {
        return std::find_if(asked.decisions.begin(), asked.decisions.end(),
                            [&](const PassDecision& d) { return d.pass == pass; }) -
               asked.decisions.begin();
    };
    EXPECT_LT(at("ssr-composite"), at("bloom"));
    EXPECT_EQ(at("bloom") + 1, at("tonemap"));
}

TEST(BloomPlan, SceneExtrasBloomIsTrueOrFalse) {
    json doc = triangleGltf();
    doc["scenes"][0]["name"] = "street";
    doc["scenes"][0]["extras"] = {{"cliphud", {{"bloom", true}}}};
    EXPECT_TRUE(importJson(doc).bloom);
    doc["scenes"][0]["extras"] = {{"cliphud", {{"bloom", false}}}};
    EXPECT_FALSE(importJson(doc).bloom);
    EXPECT_FALSE(importJson(triangleGltf()).bloom);
    doc["scenes"][0]["extras"] = {{"cliphud", {{"bloom", "yes"}}}};
    expectOneLine(importFailure(doc, "street.gltf"), "street.gltf",
                  {"scene 0 'street' extras.cliphud.bloom must be true or false"});
}

class BloomFrame : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        sharedContext().resize(96, 54);
    }
};

bool ranPass(const FrameStats& f, const std::string& name) {
    return std::any_of(f.passes.begin(), f.passes.end(),
                       [&](const PassRecord& p) { return p.name == name && !p.culled; });
}

bool hasTarget(const FrameStats& f, const std::string& name) {
    return std::any_of(f.targets.begin(), f.targets.end(),
                       [&](const TargetRecord& t) { return t.name == name; });
}

TEST_F(BloomFrame, NoBloomPassNorTargetUnlessItRuns) {
    auto session = testSession(wetRoadScene());
    Settings plain;
    session->draw(defaultView(*session, plain));
    EXPECT_FALSE(ranPass(session->stats(), "bloom"));
    EXPECT_FALSE(hasTarget(session->stats(), "bloom chain"));
    EXPECT_FALSE(hasTarget(session->stats(), "bloomed colour"));

    Settings on = with("on");
    session->draw(defaultView(*session, on));
    EXPECT_TRUE(ranPass(session->stats(), "bloom"));
    EXPECT_TRUE(hasTarget(session->stats(), "bloom chain"));
    EXPECT_TRUE(hasTarget(session->stats(), "bloomed colour"));

    auto night = testSession(nightRoadScene());
    session.reset();
    night->draw(defaultView(*night, plain));
    EXPECT_TRUE(ranPass(night->stats(), "bloom"));
    Settings off = with("off");
    night->draw(defaultView(*night, off));
    EXPECT_FALSE(ranPass(night->stats(), "bloom"));
    EXPECT_FALSE(hasTarget(night->stats(), "bloom chain"));
}

} // namespace
} // namespace cliphud::test
