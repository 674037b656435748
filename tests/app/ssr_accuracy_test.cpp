// `cliphud bench ssr` end to end at a small size: the screen-space reflection gets right what is
// on screen. On the pixels whose reflected object is visible (where a screen-space method can
// be right at all) the Hi-Z trace must come within 27 dB PSNR of the exact planar reference
// at full resolution. It stayed near 20 dB while the edge fade removed correct reflections near
// the left border and rays stopped 120 m out, short of the buildings further down the road.
// At half resolution (the default) 25 dB: ssr-resolve gives each pixel its own hit; the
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

// psnr_on_screen_db of the named row.
double onScreenPsnr(const std::vector<std::vector<std::string>>& csv, const std::string& name) {
    if (csv.empty()) {
        return -1.0;
    }
    std::size_t column = 0;
    while (column < csv[0].size() && csv[0][column] != "psnr_on_screen_db") {
        ++column;
    }
    for (const auto& row : csv) {
        if (!row.empty() && row[0] == name && column < row.size()) {
            return std::stod(row[column]);
        }
    }
    return -1.0;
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

} // namespace
} // namespace cliphud::test
