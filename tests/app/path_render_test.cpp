// `cliphud render --path`: frames on a fixed time step, the same images on every run, path
// events that change settings mid-render (SSR off at t = 1: the wet road changes, nothing
// else), a progress bar on stderr, and --video without ffmpeg.

#include "app/io/png_file.h"
#include "tests/support/image_compare.h"
#include "tests/support/read_file.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace cliphud::test {
namespace {

// Quoted: the checkout may lie on a path with spaces.
const std::string kToggle =
    shellQuote(std::string(CLIPHUD_GOLDEN_DIR) + "/../../assets/paths/ssr_toggle.json");

std::string frame(const std::string& dir, int i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%05d.png", i);
    return dir + name;
}

// Largest channel difference between a and b inside [x0, x1) x [y0, y1), as fractions of the
// size, and the mean of the per-pixel largest difference.
struct BoxDifference {
    int max = 0;
    double mean = 0.0;
};
BoxDifference boxDifference(const Image& a, const Image& b, double x0, double y0, double x1,
                            double y1) {
    BoxDifference d;
    int count = 0;
    for (int y = int(y0 * a.height); y < int(y1 * a.height); ++y) {
        for (int x = int(x0 * a.width); x < int(x1 * a.width); ++x) {
            const std::uint8_t* p = a.at(x, y);
            const std::uint8_t* q = b.at(x, y);
            int m = 0;
            for (int c = 0; c < 3; ++c) {
                m = std::max(m, std::abs(int(p[c]) - int(q[c])));
            }
            d.max = std::max(d.max, m);
            d.mean += m;
            ++count;
        }
    }
    d.mean /= std::max(count, 1);
    return d;
}

TEST(RenderPath, TwoRunsGiveIdenticalImages) {
    std::string a = freshDir("render_path_run_a");
    std::string b = freshDir("render_path_run_b");
    std::string args = "render --path default --fps 4 --frames 6 --size 160x90 --out ";
    CommandResult ra = runCliphud(args + a);
    CommandResult rb = runCliphud(args + b);
    ASSERT_EQ(ra.exitCode, 0) << ra.err;
    ASSERT_EQ(rb.exitCode, 0) << rb.err;
    for (int i = 0; i < 6; ++i) {
        std::string fa = readFile(frame(a, i));
        ASSERT_FALSE(fa.empty()) << i;
        EXPECT_EQ(fa, readFile(frame(b, i))) << "frame " << i << " differs between two runs";
    }
    // The camera moves along the path: consecutive frames are different pictures.
    EXPECT_NE(readFile(frame(a, 0)), readFile(frame(a, 5)));
    EXPECT_NE(ra.err.find("render: 6/6 frame_00005.png"), std::string::npos) << ra.err;
}

TEST(RenderPath, EventTurnsSsrOffOnTheRoadOnly) {
    // The camera holds still from t = 0 to 2, looking back over the start where no traffic
    // drives; the path's event turns SSR off at t = 1 (frame 30 at 30 fps).
    std::string dir = freshDir("render_path_ssr_event");
    CommandResult r = runCliphud("render --path " + kToggle + " --frames 31 --size 320x180 --out " +
                                 dir + " --stats " + dir + "/stats.json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The event reached the renderer: SSR composited on frame 29, not on frame 30.
    nlohmann::json stats = nlohmann::json::parse(std::ifstream(dir + "/stats.json"));
    auto composited = [&](int frameIndex) {
        for (const auto& p : stats["frames"][frameIndex]["passes"]) {
            if (p["name"] == "ssr-composite") {
                return p["ran"].get<bool>();
            }
        }
        return false;
    };
    EXPECT_TRUE(composited(29));
    EXPECT_FALSE(composited(30));
    Image before = readPng(frame(dir, 29));
    Image after = readPng(frame(dir, 30));
    writePng(dir + "/diff.png", diffImage(before, after));
    // The road in front of the camera reflects only the sky here: where SSR rays miss, the
    // composite shows the same prefiltered environment the forward pass adds without SSR
    // (issue 15, item 2), so turning SSR off leaves it as it was, up to the reflections'
    // per-frame jitter and half-float rounding.
    EXPECT_LE(boxDifference(before, after, 0.3, 0.75, 0.7, 1.0).mean, 1.0);
    // Sky, lamp post, grass on both sides: the same.
    EXPECT_LE(boxDifference(before, after, 0.0, 0.0, 1.0, 0.45).max, 1);
    EXPECT_LE(boxDifference(before, after, 0.0, 0.52, 0.1, 0.8).max, 1);
    EXPECT_LE(boxDifference(before, after, 0.9, 0.52, 1.0, 0.7).max, 1);
}

TEST(RenderPath, FramesCoverTheWholePathByDefault) {
    std::string dir = freshDir("render_path_length");
    // ssr_toggle.json is an open path of 5 s: 5 x 4 + 1 frames at 4 fps, the last on its end.
    CommandResult r = runCliphud("render --path " + kToggle + " --fps 4 --size 64x36 --out " + dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(frame(dir, 20)));
    EXPECT_FALSE(std::filesystem::exists(frame(dir, 21)));
}

TEST(RenderPath, VideoWithoutFfmpegSaysSoBeforeRendering) {
    std::string dir = freshDir("render_path_no_ffmpeg");
    CommandResult r = runCliphud("render --path default --frames 2 --size 64x36 --out " + dir +
                                     " --video " + dir + "/drive.mp4",
                                 "PATH=/nonexistent");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--video: ffmpeg is not installed"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(frame(dir, 0)));
}

TEST(RenderPath, VideoThroughFfmpegWhenInstalled) {
    if (runShell("command -v ffmpeg").exitCode != 0) {
        GTEST_SKIP() << "ffmpeg is not installed";
    }
    std::string dir = freshDir("render_path_video");
    CommandResult r = runCliphud("render --path default --fps 10 --frames 10 --size 161x91 --out " +
                                 dir + " --video " + dir + "/drive.mp4");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_GT(std::filesystem::file_size(dir + "/drive.mp4"), 1000u);
    // Every frame made it in, padded to the even size yuv420p needs.
    CommandResult probe = runShell("ffprobe -v error -show_entries stream=width,height,nb_frames "
                                   "-of compact " +
                                   dir + "/drive.mp4");
    if (probe.exitCode == 0) {
        EXPECT_NE(probe.out.find("width=162|height=92|nb_frames=10"), std::string::npos)
            << probe.out;
    }
}

TEST(RenderPath, PathAndCameraTogetherIsAUsageError) {
    CommandResult r = runCliphud("render --path default --camera 0 --out x");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--path or --camera"), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test
