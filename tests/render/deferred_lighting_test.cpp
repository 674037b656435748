// Deferred shading (render.shading=deferred): the same pictures as forward shading, to within
// what its surface data rounds (an sRGB 8-bit base colour, half-float normals, positions from a
// 32-bit view depth): the day road with its sun shadows and glass, the night road with 35 clustered
// lights and the lamps' and headlights' shadows, and a road whose car bodies blend, drawn over
// the lit road by forward-blend. Its passes and targets exist only in frames that use it, and
// a multisampled frame shades forward.

#include "render/gl/readback.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"
#include "tests/support/image_compare.h"

#include <algorithm>
#include <cmath>

namespace cliphud::test {
namespace {

class DeferredShading : public GlTest {};

struct Frame {
    Image image;
    FrameStats stats;
};

Frame render(Scene scene, const std::string& shading, int msaa = 1,
             const std::string& ssrMethod = "hiz", float zNear = 0.0f) {
    EglContext& context = sharedContext();
    context.resize(320, 180);
    auto session = testSession(std::move(scene));
    Settings settings;
    settings.set("render.shading", shading);
    settings.set("render.msaa", std::to_string(msaa));
    settings.set("ssr.method", ssrMethod);
    FrameView view = defaultView(*session, settings);
    if (zNear > 0.0f) {
        view.camera.zNear = zNear;
    }
    session->draw(view);
    RenderTarget t = context.target();
    return {gl::readPixels(t.framebuffer, t.width, t.height), session->stats()};
}

bool ran(const FrameStats& f, const std::string& pass) {
    return std::any_of(f.passes.begin(), f.passes.end(),
                       [&](const PassRecord& p) { return p.name == pass && !p.culled; });
}

bool hasTarget(const FrameStats& f, const std::string& name) {
    return std::any_of(f.targets.begin(), f.targets.end(),
                       [&](const TargetRecord& t) { return t.name == name; });
}

// PSNR of `b` against `a` over the RGB channels, in dB (8-bit).
double psnr(const Image& a, const Image& b) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        if (i % 4 == 3) {
            continue;
        }
        double d = double(a.pixels[i]) - double(b.pixels[i]);
        sum += d * d;
        ++n;
    }
    double mse = sum / double(std::max<std::size_t>(n, 1));
    return mse == 0.0 ? 100.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

void expectSameAsForward(const Scene& scene, const char* what, const std::string& ssrMethod = "hiz",
                         float zNear = 0.0f) {
    const Frame forward = render(scene, "forward", 1, ssrMethod, zNear);
    const Frame deferred = render(scene, "deferred", 1, ssrMethod, zNear);
    EXPECT_FALSE(ran(forward.stats, "deferred-lighting")) << what;
    EXPECT_TRUE(ran(deferred.stats, "deferred-lighting")) << what;
    const ImageDifference d = compareImages(forward.image, deferred.image);
    ASSERT_TRUE(d.sameSize);
    // Measured 61-64 dB and at most 2/255 at 960x540 on llvmpipe; a light or shadow lost, or
    // lit twice, is far below.
    EXPECT_GT(psnr(forward.image, deferred.image), 50.0) << what;
    EXPECT_LE(d.maxChannel, 8) << what;
    EXPECT_EQ(d.fractionOver, 0.0) << what;
}

TEST_F(DeferredShading, TheDayRoadLooksAsForward) {
    expectSameAsForward(wetRoadScene(), "day road");
}

TEST_F(DeferredShading, TheNightRoadLooksAsForward) {
    expectSameAsForward(nightRoadScene(), "night road");
}

// The Khronos TransmissionTest sample's camera has its near plane at 5.6e-5 m: a position
// rebuilt from the window depth was centimetres off there and the sun's shadow lookups broke
// into noise (22.9 dB against forward). The stored view depth keeps it in place.
TEST_F(DeferredShading, ATinyNearPlaneKeepsTheShadowsInPlace) {
    expectSameAsForward(wetRoadScene(), "near plane 5e-5 m", "hiz", 5e-5f);
}

// The planar reference draws the mirrored scene forward (no deferred-lighting runs for it): its
// reflection is lit as with forward shading.
TEST_F(DeferredShading, ThePlanarReflectionIsLitToo) {
    expectSameAsForward(wetRoadScene(), "planar reflection", "planar");
}

// Without glass there is no transmission stage to draw the blended car bodies after the lights:
// forward-blend does, over the lit road, as the forward pass would have.
TEST_F(DeferredShading, BlendedDrawsComeAfterTheLights) {
    Scene s = wetRoadScene();
    int blended = 0;
    for (Material& m : s.materials) {
        m.transmission.factor = 0.0f;
        if (m.name.find("car") != std::string::npos || m.name.find("body") != std::string::npos) {
            m.alphaMode = AlphaMode::Blend;
            m.baseColor.a = 0.5f;
            ++blended;
        }
    }
    ASSERT_GT(blended, 0) << "the road scene has car materials";
    expectSameAsForward(s, "blended cars");
    const Frame deferred = render(s, "deferred");
    EXPECT_TRUE(ran(deferred.stats, "forward-blend"));
    EXPECT_FALSE(ran(render(s, "forward").stats, "forward-blend"));
}

TEST_F(DeferredShading, ItsTargetsExistOnlyWhereItRuns) {
    const Frame forward = render(wetRoadScene(), "forward");
    EXPECT_FALSE(hasTarget(forward.stats, "surface base"));
    EXPECT_FALSE(hasTarget(forward.stats, "surface shape"));
    const Frame deferred = render(wetRoadScene(), "deferred");
    EXPECT_TRUE(hasTarget(deferred.stats, "surface base"));
    EXPECT_TRUE(hasTarget(deferred.stats, "surface shape"));
}

// Deferred shading keeps one surface per pixel: a multisampled frame shades forward, and says so.
TEST_F(DeferredShading, MultisampledFramesShadeForward) {
    const Frame msaa = render(wetRoadScene(), "deferred", 4);
    EXPECT_FALSE(ran(msaa.stats, "deferred-lighting"));
    EXPECT_FALSE(hasTarget(msaa.stats, "surface shape"));
    EXPECT_TRUE(ran(msaa.stats, "msaa-resolve"));
}

// SSR off: deferred shading writes the normals for itself, and reflective pixels must then keep
// their environment reflection in the colour (nothing else adds it).
TEST_F(DeferredShading, WithoutSsrTheRoadStillReflectsTheSky) {
    Scene s = wetRoadScene();
    EglContext& context = sharedContext();
    context.resize(320, 180);
    Image images[2];
    const char* shadings[2] = {"forward", "deferred"};
    for (int i = 0; i < 2; ++i) {
        auto session = testSession(s);
        Settings settings;
        settings.set("render.shading", shadings[i]);
        settings.set("ssr.enabled", "false");
        session->draw(defaultView(*session, settings));
        RenderTarget t = context.target();
        images[i] = gl::readPixels(t.framebuffer, t.width, t.height);
    }
    EXPECT_GT(psnr(images[0], images[1]), 50.0);
}

} // namespace
} // namespace cliphud::test
