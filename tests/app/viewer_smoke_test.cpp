// The real viewer window under Xvfb: GLFW, the ImGui panel and the renderer together, five
// frames, a screenshot, and a check that the picture shows a scene and the panel.

#include "app/io/png_file.h"
#include "tests/support/image_compare.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

TEST(ViewerSmoke, FiveFramesUnderXvfbGiveAPicture) {
    ASSERT_EQ(runShell("command -v xvfb-run").exitCode, 0)
        << "xvfb-run is missing: install xvfb and xauth (the README's test command does)";
    std::string dir = freshDir("viewer_smoke");
    std::string shot = dir + "/viewer.png";
    CommandResult r =
        runShell(std::string("xvfb-run -a -s '-screen 0 1280x720x24' ") + shellQuote(CLIPHUD_EXE) +
                 " view --size 640x360 --frames 5 --screenshot " + shot);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Image img = readPng(shot);
    EXPECT_EQ(img.width, 640);
    EXPECT_EQ(img.height, 360);
    ImageVariety v = measureVariety(img);
    EXPECT_GT(v.distinctColours, 200);
    EXPECT_GT(v.lumaStdDev, 10.0);
    // The ImGui panel's title bar sits at the top left (dark blue-grey in the dark style);
    // the road scene's sky is bright there.
    const std::uint8_t* panel = img.at(40, 15);
    const std::uint8_t* sky = img.at(600, 15);
    EXPECT_LT(int(panel[0]) + panel[1] + panel[2], int(sky[0]) + sky[1] + sky[2]);
}

} // namespace
} // namespace cliphud::test
