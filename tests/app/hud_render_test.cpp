// The HUD end to end through `cliphud render --markers`: what a user sees along the built-in
// drive, checked from the markers file, and a golden image of the HUD over the road scene.
//
// Golden tolerances (same reasoning as tests/render/golden_render_test.cpp, plus text): the
// reference was rendered on Mesa llvmpipe; another driver may round the 8-bit conversion or
// rasterise an edge pixel of a glyph or an arrow differently. Mean channel difference at most
// 0.6, at most 0.6% of pixels off by more than 8. A missing arrow, label or marker, or one in
// the wrong place, changes well over that.

#include "app/io/png_file.h"
#include "tests/support/image_compare.h"
#include "tests/support/run_command.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

namespace cliphud::test {
namespace {

const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

std::vector<nlohmann::json> readLines(const std::string& path) {
    std::vector<nlohmann::json> lines;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(nlohmann::json::parse(line));
    }
    return lines;
}

TEST(HudRender, MarkersFileHasEveryObjectEveryFrame) {
    const std::string dir = freshDir("hud_markers");
    CommandResult r = runCliphud("render --path default --frames 12 --size 320x180 --out " + dir +
                                     " --markers " + dir + "/m.jsonl",
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<nlohmann::json> lines = readLines(dir + "/m.jsonl");
    ASSERT_EQ(lines.size(), 12u);
    EXPECT_FALSE(std::filesystem::exists(dir + "/m.jsonl.partial"));
    for (std::size_t f = 0; f < lines.size(); ++f) {
        EXPECT_EQ(lines[f]["frame"], f);
        ASSERT_GE(lines[f]["objects"].size(), 5u); // Car 12, Oncoming 7, Van 3, hazard, Exit 4
        for (const nlohmann::json& o : lines[f]["objects"]) {
            for (const char* key : {"id", "state", "wasInside", "behind", "occluded", "screen",
                                    "edge", "angle", "distance"}) {
                EXPECT_TRUE(o.contains(key)) << key;
            }
            EXPECT_TRUE(std::isfinite(o["angle"].get<double>()));
        }
    }
}

// Along the default drive the hazard cone stays behind the start: it shows only as an arrow
// on the border, pointing down-ish (behind you), never as an on-screen marker.
TEST(HudRender, HazardBehindTheStartIsOnlyAnArrow) {
    const std::string dir = freshDir("hud_hazard");
    CommandResult r = runCliphud("render --path default --frames 90 --fps 30 --size 320x180 "
                                 "--out " +
                                     dir + " --markers " + dir + "/m.jsonl",
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    int behindFrames = 0;
    for (const nlohmann::json& frame : readLines(dir + "/m.jsonl")) {
        const nlohmann::json* hazard = nullptr;
        for (const nlohmann::json& o : frame["objects"]) {
            hazard = o["kind"] == "hazard" ? &o : hazard;
        }
        ASSERT_NE(hazard, nullptr);
        if (!(*hazard)["behind"].get<bool>()) {
            continue;
        }
        ++behindFrames;
        EXPECT_FALSE((*hazard)["wasInside"].get<bool>()) << frame["frame"];
        EXPECT_NE((*hazard)["state"], "inside");
        EXPECT_NE((*hazard)["edge"], "none") << frame["frame"];
        // An arrow on the border of the 320x180 view (inside the 24 px safe margin).
        const float x = (*hazard)["arrow"][0], y = (*hazard)["arrow"][1];
        const bool onBorder = std::abs(x - 24.0f) < 0.5f || std::abs(x - 296.0f) < 0.5f ||
                              std::abs(y - 24.0f) < 0.5f || std::abs(y - 156.0f) < 0.5f;
        EXPECT_TRUE(onBorder) << "frame " << frame["frame"] << ": " << x << ", " << y;
    }
    EXPECT_GT(behindFrames, 30); // it is behind for a good part of the first three seconds
}

// A target crossing the border moves continuously: at 60 fps no object's drawn position (the
// marker inside, the arrow outside) jumps by more than a few pixels between frames where its
// inside/outside state changes.
TEST(HudRender, CrossingTheBorderIsContinuous) {
    const std::string dir = freshDir("hud_crossing");
    // The drive passes the oncoming car at about 7.6 s and the van at about 9.4 s; small frames
    // keep 17 s at 60 fps quick.
    CommandResult r = runCliphud("render --path default --frames 1000 --fps 60 --size 160x90 "
                                 "--set overlay.stacking=false --out " +
                                     dir + " --markers " + dir + "/m.jsonl",
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::map<std::string, nlohmann::json> last;
    int crossings = 0;
    for (const nlohmann::json& frame : readLines(dir + "/m.jsonl")) {
        for (const nlohmann::json& o : frame["objects"]) {
            const std::string id = o["id"];
            auto previous = last.find(id);
            if (previous != last.end()) {
                const nlohmann::json& p = previous->second;
                const bool wasInside = p["state"] == "inside" || p["state"] == "occluded";
                const bool isInside = o["state"] == "inside" || o["state"] == "occluded";
                if (wasInside != isInside && p["state"] != "behind" && o["state"] != "behind") {
                    ++crossings;
                    auto drawn = [](const nlohmann::json& m, bool inside) {
                        const nlohmann::json& v = inside ? m["screen"] : m["arrow"];
                        return std::pair<float, float>(v[0], v[1]);
                    };
                    auto [x0, y0] = drawn(p, wasInside);
                    auto [x1, y1] = drawn(o, isInside);
                    EXPECT_LT(std::hypot(x1 - x0, y1 - y0), 6.0f)
                        << id << " at frame " << frame["frame"];
                }
            }
            last[id] = o;
        }
    }
    EXPECT_GT(crossings, 0) << "the drive should carry some object across the border";
}

TEST(HudRender, GoldenImageWithArrowsAndLabels) {
    const std::string dir = freshDir("hud_golden");
    CommandResult r = runCliphud("render --size 320x180 --out " + dir, kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::filesystem::path golden =
        std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "hud_default_320x180.png";
    Image actual = readPng(dir + "/frame_00000.png");
    if (std::getenv("CLIPHUD_UPDATE_GOLDEN") != nullptr) {
        writePng(golden, actual);
        GTEST_SKIP() << "rewrote " << golden;
    }
    Image expected = readPng(golden);
    ImageDifference d = compareImages(expected, actual);
    const bool ok = d.sameSize && d.meanChannel <= 0.6 && d.fractionOver <= 0.006;
    if (!ok) {
        writePng(dir + "/hud_actual.png", actual);
        if (d.sameSize) {
            writePng(dir + "/hud_diff.png", diffImage(expected, actual));
        }
    }
    EXPECT_TRUE(ok) << "HUD render differs from " << golden << ": mean " << d.meanChannel
                    << ", pixels over 8: " << d.fractionOver * 100 << "%; see " << dir;
    // The same view without the HUD must fail the same check: the HUD is really drawn.
    CommandResult off = runCliphud(
        "render --size 320x180 --set overlay.enabled=false --out " + dir + "/off", kNoDisplay);
    ASSERT_EQ(off.exitCode, 0) << off.err;
    ImageDifference without = compareImages(expected, readPng(dir + "/off/frame_00000.png"));
    EXPECT_TRUE(without.meanChannel > 0.6 || without.fractionOver > 0.006);
}

} // namespace
} // namespace cliphud::test
