// --camera ego through the cliphud binary: it needs a feed to ride, the viewer takes no other
// --camera value, and a render whose feed names no host vehicle says so and uses the default
// camera.

#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace cliphud::test {
namespace {

const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

TEST(EgoCameraCli, NeedsAFeed) {
    for (const std::string cmd : {"render --out x --camera ego", "view --camera ego"}) {
        CommandResult r = runCliphud(cmd, kNoDisplay);
        EXPECT_EQ(r.exitCode, 2) << cmd << ": " << r.err;
        EXPECT_NE(r.err.find("--camera ego: rides the host vehicle of a --feed"), std::string::npos)
            << r.err;
    }
}

TEST(EgoCameraCli, ViewerTakesOnlyEgo) {
    CommandResult r = runCliphud("view --camera 0 --feed stdin", kNoDisplay);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("--camera: the viewer takes 'ego'"), std::string::npos) << r.err;
}

TEST(EgoCameraCli, RenderWithoutAHostVehicleWarns) {
    const std::string markers =
        (std::filesystem::temp_directory_path() / "ego_camera_cli_markers.jsonl").string();
    CommandResult r = runCliphud("render --size 64x36 --frames 2 --camera ego --feed stdin "
                                 "--markers " +
                                     shellQuote(markers) + " < /dev/null",
                                 kNoDisplay);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("--camera ego: the feed named no host vehicle in 2 frames"),
              std::string::npos)
        << r.err;
}

} // namespace
} // namespace cliphud::test
