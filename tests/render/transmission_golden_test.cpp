// Glass (KHR_materials_transmission, _volume, _ior) from tests/golden/gltf/glass.glb, made by
// make_transmission_sample.py, from its own camera, compared with a checked-in reference
// image: a clear sphere that turns the stripes behind it over, a frosted pane that blurs them,
// an amber slab that shifts and tints them. Tolerances as golden_render_test.cpp's (same
// renderer, other Mesa builds round and rasterise edges a little differently).
//
// On failure the actual picture and a diff are written next to the test binary.
// CLIPHUD_UPDATE_GOLDEN=1 rewrites the reference instead, after a person has looked at it.

#include "app/io/png_file.h"
#include "app/io/scene_file.h"
#include "render/gl/readback.h"
#include "tests/support/gl_test.h"
#include "tests/support/image_compare.h"

#include <cstdlib>
#include <filesystem>

namespace cliphud::test {
namespace {

class TransmissionGolden : public GlTest {};

Image renderGlass(const Settings& settings = Settings()) {
    EglContext& context = sharedContext();
    context.resize(240, 135);
    auto session = testSession(loadScene(std::string(CLIPHUD_GOLDEN_DIR) + "/gltf/glass.glb"));
    session->draw(defaultView(*session, settings));
    EXPECT_TRUE(session->plan().runs("transmission-copy"));
    RenderTarget t = context.target();
    return gl::readPixels(t.framebuffer, t.width, t.height);
}

TEST_F(TransmissionGolden, GlassMatchesReference) {
    const std::filesystem::path golden =
        std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "transmission_glass_240x135.png";
    expectMatchesGolden(golden, renderGlass(), "transmission_glass");
}

TEST_F(TransmissionGolden, ReferenceComparisonCatchesOpaqueGlass) {
    // The thresholds must reject the glass drawn as the opaque surface it was before.
    Image expected =
        readPng(std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "transmission_glass_240x135.png");
    EglContext& context = sharedContext();
    context.resize(240, 135);
    Scene scene = loadScene(std::string(CLIPHUD_GOLDEN_DIR) + "/gltf/glass.glb");
    for (Material& m : scene.materials) {
        m.transmission = cliphud::Transmission{};
    }
    auto session = testSession(std::move(scene));
    Settings settings;
    session->draw(defaultView(*session, settings));
    EXPECT_FALSE(session->plan().runs("transmission-copy"));
    RenderTarget t = context.target();
    ImageDifference d = compareImages(expected, gl::readPixels(t.framebuffer, t.width, t.height));
    EXPECT_FALSE(withinGoldenTolerance(d));
    EXPECT_GT(d.meanChannel, 0.5);
    EXPECT_GT(d.fractionOver, 0.005);
}

} // namespace
} // namespace cliphud::test
