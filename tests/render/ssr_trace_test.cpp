// What the SSR trace writes where its ray hits, read back as floats from the default road scene
// and its default camera (Hi-Z, full resolution, no MSAA):
//  * the colour it stores is a texel of the lit colour it marched, never a blend of two
//    neighbouring texels (a bilinear sample at the hit's sub-pixel position blends a thin lamp
//    post with the sky behind it, which the planar reference never shows), also at half
//    resolution after ssr-resolve;
//  * the screen-edge fade only fades rays about to run off the screen: the reflection of the
//    building at the left border, whose rays head up the screen, keeps full confidence.

#include "render/renderer.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace cliphud::test {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;

class SsrTrace : public GlTest {};

using Readback = std::map<std::string, std::vector<float>>;

Readback renderDefault(const Settings& settings) {
    sharedContext().resize(kWidth, kHeight);
    auto session = testSession(wetRoadScene());
    Readback rb{{"hdr colour", {}}, {"ssr reflection", {}}};
    FrameView view = defaultView(*session, settings);
    view.readback = &rb;
    session->draw(view);
    return rb;
}

Settings hizFullResolution() {
    Settings s;
    s.set("ssr.method", "hiz");
    s.set("ssr.resolution", "full");
    s.set("render.msaa", "1");
    return s;
}

void expectHitColoursAreTexels(const std::string& resolution, const std::string& debug = "none") {
    Settings s = hizFullResolution();
    s.set("ssr.resolution", resolution);
    s.set("ssr.debug", debug);
    Readback rb = renderDefault(s);
    const std::vector<float>& colour = rb["hdr colour"];
    const std::vector<float>& reflection = rb["ssr reflection"];
    ASSERT_EQ(colour.size(), std::size_t(kWidth) * kHeight * 4);
    ASSERT_EQ(reflection.size(), colour.size());
    std::set<std::array<float, 3>> texels;
    for (std::size_t i = 0; i < colour.size(); i += 4) {
        texels.insert({colour[i], colour[i + 1], colour[i + 2]});
    }
    int hits = 0;
    int blended = 0;
    for (std::size_t i = 0; i < reflection.size(); i += 4) {
        if (reflection[i + 3] <= 0.0f) {
            continue;
        }
        ++hits;
        blended += texels.count({reflection[i], reflection[i + 1], reflection[i + 2]}) ? 0 : 1;
    }
    EXPECT_GT(hits, 2000) << resolution;
    EXPECT_EQ(blended, 0) << "of " << hits << " hits at " << resolution << " resolution";
}

TEST_F(SsrTrace, HitColoursAreTexelsOfTheMarchedColour) {
    expectHitColoursAreTexels("full");
}

// At half resolution ssr-resolve gives each pixel its own hit: still one texel's colour, not a
// bilinear upsample that blends reflections of different objects along their edges. (The
// reflection view keeps the resolved reflection as a target of its own; without a view the
// composite resolves the same way in place.)
TEST_F(SsrTrace, HalfResolutionHitColoursAreTexelsToo) {
    expectHitColoursAreTexels("half", "reflection");
}

TEST_F(SsrTrace, EdgeFadeKeepsRaysThatLeaveThroughAnotherBorder) {
    Settings s = hizFullResolution();
    s.set("ssr.edgeFade", "0.12");
    Readback rb = renderDefault(s);
    const std::vector<float>& reflection = rb["ssr reflection"];
    ASSERT_EQ(reflection.size(), std::size_t(kWidth) * kHeight * 4);
    // The left 8% of the screen: the building's reflection, its rays heading up the screen.
    int hits = 0;
    double confidence = 0.0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth * 8 / 100; ++x) {
            const float a = reflection[(std::size_t(y) * kWidth + std::size_t(x)) * 4 + 3];
            if (a > 0.0f) {
                ++hits;
                confidence += a;
            }
        }
    }
    ASSERT_GT(hits, 200);
    EXPECT_GT(confidence / hits, 0.95);
}

// Hi-Z may only skip cells the ray passes in front of: the lamp heads' reflections that a fine
// view-space march finds (12 cm steps, 60 m of reach), Hi-Z finds too. At 640x360 the
// pyramid's coarse levels have odd sizes (45, 22, 11 rows); when the trace spread each level's
// texels evenly over the screen its cells drifted off the pixels they hold the minimum of, and
// rays passed the lamps. The camera is the bench drive's fourth frame, where they showed.
TEST_F(SsrTrace, HiZFindsTheLampsAFineMarchFinds) {
    Settings fine = hizFullResolution();
    fine.set("ssr.method", "linear");
    fine.set("ssr.maxSteps", "512");
    fine.set("ssr.stepSize", "0.12");
    fine.set("ssr.jitter", "0");
    sharedContext().resize(640, 360);
    auto render = [](const Settings& s) {
        auto session = testSession(wetRoadScene());
        Camera c = defaultCamera(session->scene());
        const glm::vec3 forward = glm::normalize(c.target - c.eye);
        const float yaw = glm::radians(1.5f);
        c.eye.z -= 1.2f;
        c.target =
            c.eye + glm::vec3(forward.x * std::cos(yaw) - forward.z * std::sin(yaw), forward.y,
                              forward.x * std::sin(yaw) + forward.z * std::cos(yaw)) *
                        10.0f;
        Readback rb{{"ssr reflection", {}}};
        session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
        return rb["ssr reflection"];
    };
    const std::vector<float> marched = render(fine);
    const std::vector<float> hiz = render(hizFullResolution());
    ASSERT_EQ(marched.size(), hiz.size());
    int lamps = 0;
    int missed = 0;
    for (std::size_t i = 0; i < marched.size(); i += 4) {
        // Only the emissive lamp heads are this bright (radiance 8, 6, 3).
        if (marched[i + 3] > 0.0f && marched[i] > 4.0f) {
            ++lamps;
            missed += hiz[i + 3] > 0.0f && hiz[i] > 4.0f ? 0 : 1;
        }
    }
    ASSERT_GT(lamps, 50);
    EXPECT_LE(missed, lamps / 20) << "of " << lamps << " lamp pixels";
}

} // namespace
} // namespace cliphud::test
