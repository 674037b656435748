// `cliphud bench ssr` end to end at a small size: the screen-space reflection gets right what is
// on screen. On the pixels whose reflected object is visible (where a screen-space method can
// be right at all) the Hi-Z trace must come within 27 dB PSNR of the exact planar reference
// at full resolution. It stayed near 20 dB while the edge fade removed correct reflections near
// the left border and rays stopped 120 m out, short of the buildings further down the road.
// At half resolution (the default) 25 dB: the resolve gives each pixel its own hit; the
// bilinear upsample of half-size colours it replaced stayed near 22 dB. At this small size
// half resolution misses more of the one-pixel lamp posts than at the sizes the default is for.

#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

// The CSV's rows as fields; names are quoted and may hold commas ("hiz 64 thick 0.6, half").
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (char c : line) {
            if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                fields.emplace_back();
            } else {
                fields.back() += c;
            }
        }
        rows.push_back(fields);
    }
    return rows;
}

// Column `field` of the named row; -1 when either is missing.
double valueOf(const std::vector<std::vector<std::string>>& csv, const std::string& name,
               const std::string& field) {
    if (csv.empty()) {
        return -1.0;
    }
    std::size_t column = 0;
    while (column < csv[0].size() && csv[0][column] != field) {
        ++column;
    }
    for (const auto& row : csv) {
        if (!row.empty() && row[0] == name && column < row.size()) {
            return std::stod(row[column]);
        }
    }
    return -1.0;
}

double onScreenPsnr(const std::vector<std::vector<std::string>>& csv, const std::string& name) {
    return valueOf(csv, name, "psnr_on_screen_db");
}

TEST(SsrAccuracy, HiZReflectsWhatIsOnScreen) {
    const std::string dir = freshDir("ssr_accuracy");
    CommandResult r = runCliphud(
        "bench ssr --size 160x90 --frames 5 --only 'hiz 64 thick 0.6' --out " + dir, kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto csv = readCsv(dir + "/ssr.csv");
    EXPECT_GE(onScreenPsnr(csv, "hiz 64 thick 0.6"), 27.0) << r.out;
}

TEST(SsrAccuracy, HalfResolutionReflectsWhatIsOnScreen) {
    const std::string dir = freshDir("ssr_accuracy_half");
    CommandResult r = runCliphud(
        "bench ssr --size 160x90 --frames 5 --only 'hiz 64 thick 0.6, half' --out " + dir,
        kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto csv = readCsv(dir + "/ssr.csv");
    EXPECT_GE(onScreenPsnr(csv, "hiz 64 thick 0.6, half"), 25.0) << r.out;
}

// Reflections that hold still: the default (half-resolution Hi-Z, this frame's colour) has no
// temporal noise or feedback, so a still camera's reflective pixels do not change at all, and
// while driving they change no more than the exact reflection's own plus 0.002 (the goals of
// the default in the README). A method reflecting last frame's image feeds its reflection
// back into itself: with the camera still, it does not settle exactly.
TEST(SsrSteadiness, TheDefaultHoldsStillAndChangesLikeTheExactReflection) {
    const std::string dir = freshDir("ssr_steadiness");
    CommandResult r = runCliphud("bench ssr --size 160x90 --frames 6 --only planar --only "
                                 "'hiz 64 thick 0.6, half' --only 'dda 128 stride 4 thick 0.6, "
                                 "previous' --out " +
                                     dir,
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto csv = readCsv(dir + "/ssr.csv");
    const std::string def = "hiz 64 thick 0.6, half";
    EXPECT_EQ(valueOf(csv, "planar (reference)", "still_flicker_p99"), 0.0);
    EXPECT_EQ(valueOf(csv, def, "still_flicker_p99"), 0.0);
    const double planarChange = valueOf(csv, "planar (reference)", "drive_change");
    EXPECT_GT(planarChange, 0.005) << "the drive moves the reflections";
    EXPECT_LE(valueOf(csv, def, "drive_change"), planarChange + 0.002) << r.out;
    EXPECT_GT(valueOf(csv, "dda 128 stride 4 thick 0.6, previous", "still_flicker_p99"), 0.002)
        << r.out;
}

} // namespace
} // namespace cliphud::test
