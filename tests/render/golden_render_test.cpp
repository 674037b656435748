// The default road scene (the wet road file, assets/scenes/wet_road.gltf as embedded) from its
// default camera (image-based lighting from the built-in sky, the sun's cascaded shadows,
// clear-coat paint, glass windows), compared with a checked-in reference image.
//
// Tolerances (tests/support/image_compare.h): the reference was rendered by this renderer on Mesa
// llvmpipe. The same driver gives the same bytes, but another Mesa/LLVM build may round the 8-bit
// UNORM conversion differently (off by one) and rasterise a few edge pixels on the other side of a
// triangle (large single-pixel differences along silhouettes). So: mean channel difference at most
// 0.5, at most 0.5% of pixels differing by more than 8, and no channel further off than 96 (an edge
// pixel between asphalt and lane paint); a wrong colour, a missing object or a shifted camera
// breaks all three at once.
//
// On failure, the actual picture and a diff (differences in red) are written next to the test
// binary. CLIPHUD_UPDATE_GOLDEN=1 rewrites the reference instead, after a person has looked at it.

#include "app/io/png_file.h"
#include "render/gl/readback.h"
#include "render/renderer.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"
#include "tests/support/image_compare.h"

#include <cstdlib>
#include <filesystem>

namespace cliphud::test {
namespace {

class GoldenRender : public GlTest {};

Image renderDefaultScene(int width, int height, const Settings& settings = Settings()) {
    EglContext& context = sharedContext();
    context.resize(width, height);
    auto session = testSession(wetRoadScene());
    session->draw(defaultView(*session, settings));
    RenderTarget t = context.target();
    return gl::readPixels(t.framebuffer, t.width, t.height);
}

TEST_F(GoldenRender, DefaultSceneMatchesReference) {
    const std::filesystem::path golden =
        std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "default_scene_320x180.png";
    expectMatchesGolden(golden, renderDefaultScene(320, 180), "default_scene");
}

TEST_F(GoldenRender, ReferenceComparisonCatchesAWrongPicture) {
    // The thresholds above must reject a real change: the same scene with exposure doubled.
    Image expected =
        readPng(std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "default_scene_320x180.png");
    Settings brighter;
    brighter.set("render.exposure", "2");
    ImageDifference d = compareImages(expected, renderDefaultScene(320, 180, brighter));
    EXPECT_FALSE(withinGoldenTolerance(d));
    EXPECT_GT(d.meanChannel, 0.5);
    EXPECT_GT(d.fractionOver, 0.005);
}

TEST_F(GoldenRender, OnePixelTargetRenders) {
    Image one = renderDefaultScene(1, 1);
    ASSERT_EQ(one.pixels.size(), 4u);
    EXPECT_EQ(one.pixels[3], 255);
}

} // namespace
} // namespace cliphud::test
