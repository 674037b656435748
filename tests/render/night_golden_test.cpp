// The night road (assets/scenes/night_road.gltf as embedded) from its driver camera, with its
// bloom, compared with a checked-in reference image, tests/golden/night_road_320x180.png.
//
// The reference shows only the first 16 of the file's 35 lights (the moon, the six headlights,
// the nine nearest lamps): the forward shader's limit when it was rendered. When light culling
// lifts that limit, the picture rightly changes: render it again with CLIPHUD_UPDATE_GOLDEN=1,
// look at it, and commit it.
//
// Tolerances as the day road's golden (golden_render_test.cpp says why): mean channel difference
// at most 0.5, at most 0.5% of pixels off by more than 8, no channel off by more than 96. The
// night picture is mostly dark, where an off-by-one is a larger share of the value but not of
// the 8-bit range these count in; a missing lamp pool, halo or tail light breaks the first two.
//
// On failure, the actual picture and a diff are written next to the test binary.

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
    Image actual = renderNight(Settings());
    if (std::getenv("CLIPHUD_UPDATE_GOLDEN") != nullptr) {
        writePng(golden(), actual);
        GTEST_SKIP() << "rewrote " << golden();
    }
    Image expected = readPng(golden());
    ImageDifference d = compareImages(expected, actual);
    bool ok = d.sameSize && d.meanChannel <= 0.5 && d.fractionOver <= 0.005 && d.maxChannel <= 96;
    if (!ok) {
        std::filesystem::path out = std::filesystem::path(CLIPHUD_TEST_OUTPUT_DIR);
        std::filesystem::create_directories(out);
        writePng(out / "night_road_actual.png", actual);
        if (d.sameSize) {
            writePng(out / "night_road_diff.png", diffImage(expected, actual));
        }
        ADD_FAILURE() << "render differs from " << golden() << ": mean " << d.meanChannel
                      << ", max " << d.maxChannel << ", pixels over 8: " << d.fractionOver * 100
                      << "%; actual and diff written to " << out;
    }
}

TEST_F(NightGolden, ReferenceComparisonSeesTheBloom) {
    // The thresholds must reject a real change: the same view without its bloom.
    if (std::getenv("CLIPHUD_UPDATE_GOLDEN") != nullptr) {
        GTEST_SKIP();
    }
    Settings noBloom;
    noBloom.set("bloom.enabled", "off");
    ImageDifference d = compareImages(readPng(golden()), renderNight(noBloom));
    EXPECT_GT(d.meanChannel, 0.5);
}

} // namespace
} // namespace cliphud::test
