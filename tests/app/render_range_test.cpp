// `cliphud render --range FIRST:END`: the parts of a run split over machines put together are
// the whole run, byte for byte: the images, and the markers of the feed's objects (the scene
// clock, the feed replay, the path's events and the HUD's hysteresis pass through the frames
// before a range as they do in the whole run). Bad ranges are one line and exit code 2.

#include "tests/support/read_file.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace cliphud::test {
namespace {

const std::string kToggle =
    shellQuote(std::string(CLIPHUD_GOLDEN_DIR) + "/../../assets/paths/ssr_toggle.json");

std::string frameName(int i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    return name;
}

std::size_t pngCount(const std::string& dir) {
    std::size_t n = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        n += entry.path().extension() == ".png" ? 1 : 0;
    }
    return n;
}

// On a 10 Hz timed feed: a car that drives toward the camera and past it, a parked one, and a
// tailgater that comes in from behind on the right and settles straight behind the camera while
// the path holds still (0 to 2 s). Straight behind, its arrow keeps the direction it came in
// with (the behind cone's hysteresis): a range that starts then must have seen it come in.
std::string writeFeed(const std::string& dir) {
    const std::string path = dir + "/cars.jsonl";
    std::ofstream feed(path);
    for (int k = 0; k <= 55; ++k) {
        const double t = 1765000000.0 + k * 0.1;
        feed << nlohmann::json{{"id", "oncoming"},
                               {"t", t},
                               {"position", {1.8, 0.8, 30.0 - 9.0 * k * 0.1}},
                               {"size", {1.9, 1.5, 4.5}}}
                    .dump()
             << "\n";
        // Straight behind the path's first eye (0.5, 2, -4), 10 m back along its view.
        const double in = std::max(0.0, 1.0 - k * 0.1 / 0.4);
        feed << nlohmann::json{{"id", "tailgater"},
                               {"t", t},
                               {"position", {0.86 + 5.0 * in, 2.6, -14.0}},
                               {"size", {1.9, 1.5, 4.5}}}
                    .dump()
             << "\n";
        feed << nlohmann::json{{"id", "parked"}, {"t", t}, {"position", {-2.5, 0.8, 12.0}}}.dump()
             << "\n";
    }
    return path;
}

// Renders the whole run into DIR/whole and the ranges into DIR/part_N, then checks that every
// part holds exactly its frames, each byte-identical to the whole run's, and that the parts'
// markers lines put together are the whole run's.
void expectPartsMakeTheWhole(const std::string& dir, const std::string& args, int frames,
                             const std::vector<std::string>& ranges,
                             const std::vector<std::pair<int, int>>& expected) {
    const CommandResult whole =
        runCliphud(args + " --out " + dir + "/whole --markers " + dir + "/whole.jsonl");
    ASSERT_EQ(whole.exitCode, 0) << whole.err;
    ASSERT_EQ(pngCount(dir + "/whole"), std::size_t(frames));
    std::string markers;
    for (std::size_t p = 0; p < ranges.size(); ++p) {
        const std::string part = dir + "/part_" + std::to_string(p);
        const CommandResult r = runCliphud(args + " --range " + ranges[p] + " --out " + part +
                                           " --markers " + part + ".jsonl");
        ASSERT_EQ(r.exitCode, 0) << ranges[p] << ": " << r.err;
        const auto [first, end] = expected[p];
        EXPECT_NE(r.out.find("frames (" + std::to_string(first) + " to " + std::to_string(end - 1) +
                             ", 160x90)"),
                  std::string::npos)
            << r.out;
        ASSERT_EQ(pngCount(part), std::size_t(end - first)) << ranges[p];
        for (int i = first; i < end; ++i) {
            EXPECT_EQ(readFile(part + "/" + frameName(i)), readFile(dir + "/whole/" + frameName(i)))
                << "range " << ranges[p] << ", frame " << i << " differs from the whole run's";
        }
        markers += readFile(part + ".jsonl");
    }
    EXPECT_EQ(markers, readFile(dir + "/whole.jsonl"));
}

// The path's events switch SSR off at 1 s and on at 3 s; the ranges start at 0.5 s (SSR on),
// at 1.83 s (off) and at 3.83 s (on again); the last reaches past the end and stops there.
TEST(RenderRange, PartsOfAPathWithAFeedAreTheWholeRun) {
    const std::string dir = freshDir("render_range_feed");
    const std::string feed = writeFeed(dir);
    const std::string args = "render --path " + kToggle +
                             " --fps 6 --size 160x90 --feed file:" + shellQuote(feed) +
                             " --set overlay.labels=true";
    // ssr_toggle.json lasts 5 s: 31 frames at 6 fps.
    expectPartsMakeTheWhole(dir, args, 31, {"0:3", "3:11", "11:23", "23:40"},
                            {{0, 3}, {3, 11}, {11, 23}, {23, 31}});
}

// ssr.source=previous marches the previous frame's image: the frames before a range are drawn
// (not written), so the first frame of a range reflects what the whole run's did.
TEST(RenderRange, PartsMatchWhenEachFrameReflectsThePreviousOne) {
    const std::string dir = freshDir("render_range_previous");
    const std::string args =
        "render --path default --fps 10 --frames 12 --size 160x90 --set ssr.source=previous";
    expectPartsMakeTheWhole(dir, args, 12, {"0:5", "5:"}, {{0, 5}, {5, 12}});
}

// What a split needs to know: `info --path` counts the frames `render --path` takes.
TEST(RenderRange, InfoCountsThePathsFrames) {
    const CommandResult r = runCliphud("info --path " + kToggle + " --fps 6");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("(open, 3 keys, 2 events, 5.00 s at speed 1)\n"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\nframes: 31 at 6 fps"), std::string::npos) << r.out;
    const CommandResult loop = runCliphud("info --path default");
    EXPECT_NE(loop.out.find("\nframes: 600 at 30 fps"), std::string::npos) << loop.out;
    const CommandResult noPath = runCliphud("info --fps 6");
    EXPECT_EQ(noPath.exitCode, 2);
    EXPECT_EQ(noPath.out, "");
}

TEST(RenderRange, BadRangesAreOneLineAndExitCode2) {
    const std::string dir = freshDir("render_range_bad");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--range 5 --frames 10",
         "--range: expected FIRST:END (frames FIRST to END-1, or FIRST: to the end), got '5'"},
        {"--range 7:3 --frames 10", "--range 7:3: END must be after FIRST (frames FIRST to END-1)"},
        {"--range x:3 --frames 10", "--range: expected FIRST:END, frame numbers from 0 to "
                                    "1000000 (END may be left out), got 'x:3'"},
        {"--range -1:3 --frames 10", "--range: expected FIRST:END, frame numbers from 0 to "
                                     "1000000 (END may be left out), got '-1:3'"},
        {"--range 10:12 --frames 10",
         "--range: the run has 10 frames (0 to 9), there is no frame 10"},
        {"--range 40: --path " + kToggle + " --fps 6",
         "--range: the run has 31 frames (0 to 30), there is no frame 40"},
        {"--range 3:", "--range 3:: a run without --path or --frames has no end; give END"},
        {"--range 0:2 --frames 4 --video x.mp4",
         "cliphud render: --video encodes a whole run; with --range, encode the frames of all "
         "the ranges once they are together"},
    };
    for (const auto& [options, message] : cases) {
        const CommandResult r = runCliphud("render --size 32x18 --out " + dir + "/out " + options);
        EXPECT_EQ(r.exitCode, 2) << options << "\n" << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << options << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

} // namespace
} // namespace cliphud::test
