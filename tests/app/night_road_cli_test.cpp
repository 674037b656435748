// The night road as a user opens it: `cliphud info assets/scenes/night_road.gltf` loads it
// without a warning, counts its 35 lights, plans bloom because the scene asks for it (and not
// with bloom.enabled=off), `cliphud render` along its driven camera writes frames, all 20 of its
// casting spot lights get a shadow at default settings, and an atlas too small for them says so
// once in the log and in every frame's stats.

#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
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
    // Its cameras' clip planes as the file gives them, in the same number format.
    EXPECT_TRUE(has(r.out, "perspective yfov 55.0 deg, near 0.1, far 1000\n")) << r.out;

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

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

int count(const std::string& text, const std::string& part) {
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
        ++n;
    }
    return n;
}

TEST(NightRoadCli, EverySpotShadowFitsTheDefaultAtlasAndAFullOneSaysSoOnce) {
    const std::string dir = freshDir("night_road_shadows");
    CommandResult fits = runCliphud("render " + nightRoad() + " --frames 1 --size 64x36 --stats " +
                                        shellQuote(dir + "/default.json"),
                                    kNoDisplay);
    ASSERT_EQ(fits.exitCode, 0) << fits.err;
    EXPECT_FALSE(has(fits.err, "warning")) << fits.err;
    const nlohmann::json all = readJson(dir + "/default.json")["frames"][0]["shadows"];
    EXPECT_EQ(all["views"], 3 + 20) << all.dump(); // the moon's cascades, every casting spot
    EXPECT_EQ(all["spotsWithoutTile"], 0) << all.dump();

    // 1024^2 holds four 512^2 tiles: the other 16 lights cast none, frame after frame, and the
    // warning comes once.
    CommandResult full = runCliphud("render " + nightRoad() +
                                        " --path scene --fps 4 --frames 3 --size 64x36 "
                                        "--set shadows.atlasSize=1024 --stats " +
                                        shellQuote(dir + "/full.json"),
                                    kNoDisplay);
    ASSERT_EQ(full.exitCode, 0) << full.err;
    EXPECT_EQ(count(full.err, "the nearest 4 cast shadows"), 1) << full.err;
    const nlohmann::json frames = readJson(dir + "/full.json")["frames"];
    ASSERT_EQ(frames.size(), 3u);
    for (const nlohmann::json& f : frames) {
        EXPECT_EQ(f["shadows"]["views"], 3 + 4) << f["shadows"].dump();
        EXPECT_EQ(f["shadows"]["spotsWithoutTile"], 16) << f["shadows"].dump();
    }
}

} // namespace
} // namespace cliphud::test
