// The night road (assets/scenes/night_road.gltf as embedded) from its driver camera, with its
// bloom, compared with a checked-in reference image, tests/golden/night_road_320x180.png.
//
// All 35 lights (clustered), the moon's cascades and the casting lamps' and headlights' atlas.
//
// Tolerances as every golden's (tests/support/image_compare.h). The night picture is mostly dark,
// where an off-by-one is a larger share of the value but not of the 8-bit range these count in;
// a missing lamp pool, halo or tail light breaks them.

#include "app/io/png_file.h"
#include "render/gl/readback.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"
#include "tests/support/image_compare.h"

#include <cstdlib>
#include <filesystem>

namespace cliphud::test {
namespace {

class NightGolden : public GlTest {};

Image renderNight(const Settings& settings) {
    EglContext& context = sharedContext();
    context.resize(320, 180);
    auto session = testSession(nightRoadScene());
    session->draw(defaultView(*session, settings));
    RenderTarget t = context.target();
    return gl::readPixels(t.framebuffer, t.width, t.height);
}

const std::filesystem::path& golden() {
    static const std::filesystem::path p =
        std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "night_road_320x180.png";
    return p;
}

TEST_F(NightGolden, NightRoadMatchesReference) {
    expectMatchesGolden(golden(), renderNight(Settings()), "night_road");
}

TEST_F(NightGolden, ReferenceComparisonSeesTheBloom) {
    // The thresholds must reject a real change: the same view without its bloom.
    if (std::getenv("CLIPHUD_UPDATE_GOLDEN") != nullptr) {
        GTEST_SKIP();
    }
    Settings noBloom;
    noBloom.set("bloom.enabled", "off");
    ImageDifference d = compareImages(readPng(golden()), renderNight(noBloom));
    EXPECT_FALSE(withinGoldenTolerance(d));
    EXPECT_GT(d.meanChannel, 0.5);
}

} // namespace
} // namespace cliphud::test
