// Item 2 of issue 15: where an SSR ray misses, the composite shows the same prefiltered
// environment at the pixel's roughness that the forward pass adds without SSR, so SSR off and on
// differ only where a ray found something.
//
// Compared: the HDR colour with ssr.enabled=false ("hdr colour") against the colour after the
// composite with SSR on ("hdr + reflections"), on reflective pixels whose ray hit nothing
// (confidence 0). Tolerance 0.01 + 1% of the value per channel: the composite gets the weight
// through a half-float target (a relative step of 1/1024) and rebuilds the reflected direction
// from the depth buffer and an octahedral normal, where the forward pass has both exactly; a
// coloured weight's chroma comes through a 10-bit target (at most 1/2046 of its largest part).

#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <map>

namespace cliphud::test {
namespace {

class SsrEnvironmentTest : public GlTest {};

using Readback = std::map<std::string, std::vector<float>>;

Readback render(Scene scene, const Camera* camera, int width, int height,
                const std::vector<std::string>& settings) {
    sharedContext().resize(width, height);
    auto session = testSession(std::move(scene));
    Settings s;
    for (const std::string& a : settings) {
        s.assign(a);
    }
    Readback rb{{"hdr colour", {}},
                {"hdr + reflections", {}},
                {"normal+roughness", {}},
                {"ssr reflection", {}}};
    FrameView view = defaultView(*session, s);
    if (camera) {
        view.camera = *camera;
    }
    view.readback = &rb;
    session->draw(view);
    return rb;
}

struct Agreement {
    std::size_t compared = 0;
    std::size_t disagreeing = 0;
    float worst = 0.0f;
};

// Reflective misses of `on` against the same pixels of `off`.
Agreement compareMisses(const Readback& off, const Readback& on, float cutoff) {
    Agreement a;
    const std::vector<float>& base = off.at("hdr colour");
    const std::vector<float>& composite = on.at("hdr + reflections");
    const std::vector<float>& nr = on.at("normal+roughness");
    const std::vector<float>& traced = on.at("ssr reflection");
    EXPECT_EQ(base.size(), composite.size());
    EXPECT_EQ(nr.size(), composite.size());
    EXPECT_EQ(traced.size(), composite.size());
    if (base.size() != composite.size() || nr.size() != composite.size() ||
        traced.size() != composite.size()) {
        return a;
    }
    for (std::size_t i = 0; i < base.size(); i += 4) {
        if (!(nr[i + 2] < cutoff) || traced[i + 3] != 0.0f) {
            continue; // not reflective, or the ray found something
        }
        ++a.compared;
        bool bad = false;
        for (std::size_t c = 0; c < 3; ++c) {
            const float d = std::abs(base[i + c] - composite[i + c]);
            a.worst = std::max(a.worst, d);
            bad = bad || d > 0.01f + 0.01f * std::abs(base[i + c]);
        }
        a.disagreeing += bad ? 1 : 0;
    }
    return a;
}

void expectMirrorAgrees(const Material& mirror) {
    Scene scene = quadScene(glm::vec3(20.0f, 20.0f, 1.0f), glm::vec4(1.0f), &mirror);
    scene.nodes[0].rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
    scene.updateWorldTransforms();
    Camera camera;
    camera.eye = {0.0f, 2.0f, 8.0f};
    camera.target = {0.0f, 0.0f, 0.0f};
    // Marching methods only: planar shows its mirrored render (the sharp background) on the
    // plane, not the environment, by design (it is the exact reference for hits).
    for (const char* method : {"hiz", "linear", "dda"}) {
        const std::string m = std::string("ssr.method=") + method;
        Readback off = render(scene, &camera, 96, 64, {m, "ssr.enabled=false"});
        Readback on = render(scene, &camera, 96, 64, {m, "ssr.resolution=full"});
        Agreement a = compareMisses(off, on, 0.3f);
        EXPECT_GT(a.compared, 1000u) << mirror.name << " " << method;
        EXPECT_EQ(a.disagreeing, 0u) << mirror.name << " " << method << ": worst " << a.worst;
    }
}

TEST_F(SsrEnvironmentTest, AMirrorWithNothingToReflectLooksTheSameWithAndWithoutSsr) {
    Material wet;
    wet.name = "wet";
    wet.metallic = 0.0f;
    wet.roughness = 0.1f;
    wet.baseColor = glm::vec4(0.1f, 0.1f, 0.12f, 1.0f);
    expectMirrorAgrees(wet);
}

// Item 6: a coloured F0 keeps its tint with SSR on (the weight's chroma target; it was a grey
// weight, and gold's yellow sky turned grey).
TEST_F(SsrEnvironmentTest, AGoldMirrorWithNothingToReflectKeepsItsTintWithSsr) {
    Material gold;
    gold.name = "gold";
    gold.metallic = 1.0f;
    gold.roughness = 0.05f;
    gold.baseColor = glm::vec4(1.0f, 0.766f, 0.336f, 1.0f);
    expectMirrorAgrees(gold);
}

TEST_F(SsrEnvironmentTest, TheWetRoadDiffersOnlyWhereSsrFoundAnObject) {
    Readback off = render(wetRoadScene(), nullptr, 320, 180, {"ssr.enabled=false"});
    Readback on = render(wetRoadScene(), nullptr, 320, 180, {"ssr.resolution=full"});
    Agreement a = compareMisses(off, on, 0.3f);
    EXPECT_GT(a.compared, 2000u); // the road toward the horizon and the open sky above it
    EXPECT_EQ(a.disagreeing, 0u) << "worst " << a.worst << " over " << a.compared;
}

} // namespace
} // namespace cliphud::test
