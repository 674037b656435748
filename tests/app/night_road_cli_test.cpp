// The night road as a user opens it: `cliphud info assets/scenes/night_road.gltf` loads it
// without a warning, counts its 35 lights, plans bloom because the scene asks for it (and not
// with bloom.enabled=off), and `cliphud render` along its driven camera writes frames.

#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace cliphud::test {
namespace {

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

// Quoted for the shell: the checkout may lie under a path with spaces.
std::string nightRoad() {
    return shellQuote((std::filesystem::path(CLIPHUD_GOLDEN_DIR).parent_path().parent_path() /
                       "assets" / "scenes" / "night_road.gltf")
                          .string());
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(NightRoadCli, InfoListsItsLightsAndBloom) {
    CommandResult r = runCliphud("info " + nightRoad(), kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(has(r.err, "warning")) << r.err;
    EXPECT_TRUE(has(r.out, "lights: 35")) << r.out;
    EXPECT_TRUE(has(r.out, "yes bloom")) << r.out;
    EXPECT_TRUE(has(r.out, "extras cliphud.bloom")) << r.out;
    EXPECT_TRUE(has(r.out, "night drive")) << r.out;

    CommandResult off = runCliphud("info " + nightRoad() + " --set bloom.enabled=off", kNoDisplay);
    ASSERT_EQ(off.exitCode, 0) << off.out;
    EXPECT_TRUE(has(off.out, "no  bloom             bloom.enabled=off")) << off.out;
}

TEST(NightRoadCli, RendersAlongItsNightDrive) {
    const std::string dir = freshDir("night_road_cli");
    CommandResult r = runCliphud("render " + nightRoad() + " --path scene --fps 2 --frames 2 " +
                                     "--size 64x36 --out " + dir,
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir + "/frame_00001.png")) << r.err;
}

} // namespace
} // namespace cliphud::test
