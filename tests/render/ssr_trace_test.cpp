// What the SSR trace writes where its ray hits, read back as floats from the default road scene
// and its default camera (Hi-Z, full resolution, no MSAA):
//  * the colour it stores is a texel of the lit colour it marched, never a blend of two
//    neighbouring texels (a bilinear sample at the hit's sub-pixel position blends a thin lamp
//    post with the sky behind it, which the planar reference never shows), also at half
//    resolution after ssr-resolve;
//  * the screen-edge fade only fades rays about to run off the screen: the reflection of the
//    building at the left border, whose rays head up the screen, keeps full confidence.

#include "render/renderer.h"
#include "render/scene/default_scene.h"
#include "tests/support/gl_test.h"

#include <array>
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
    Scene scene = makeDefaultScene();
    GpuScene gpu(scene);
    Renderer renderer;
    Readback rb{{"hdr colour", {}}, {"ssr reflection", {}}};
    FrameInput in;
    in.scene = &scene;
    in.gpu = &gpu;
    in.camera = defaultCamera(scene);
    in.target = sharedContext().target();
    in.settings = &settings;
    in.readback = &rb;
    renderer.render(in);
    return rb;
}

Settings hizFullResolution() {
    Settings s;
    s.set("ssr.method", "hiz");
    s.set("ssr.resolution", "full");
    s.set("render.msaa", "1");
    return s;
}

void expectHitColoursAreTexels(const std::string& resolution) {
    Settings s = hizFullResolution();
    s.set("ssr.resolution", resolution);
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
// bilinear upsample that blends reflections of different objects along their edges.
TEST_F(SsrTrace, HalfResolutionHitColoursAreTexelsToo) {
    expectHitColoursAreTexels("half");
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

} // namespace
} // namespace cliphud::test
