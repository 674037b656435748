// `cliphud bench shadows` end to end on a tiny sweep: it writes its four files, and what it
// measures behaves as shadow maps should against the ray-cast reference (a larger map and more
// cascades come closer; the default is close: a fraction of a percent of pixels wrong).

#include "tests/support/bench_csv.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace cliphud::test {
namespace {

TEST(BenchShadows, TinySweepWritesFilesAndLargerMapsComeCloser) {
    const std::string dir = freshDir("bench_shadows");
    const std::string coarse = "512 px, 1 cascade, filter 1";
    const std::string fine = "2048 px, 3 cascades, filter 1";
    CommandResult r = runCliphud("bench shadows --size 320x180 --frames 3 --only '" + coarse +
                                     "' --only '" + fine + "' --out " + dir,
                                 "env -u DISPLAY -u WAYLAND_DISPLAY");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("ray-cast"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("clock "), std::string::npos) << r.out;
    const BenchCsv csv = readBenchCsv(dir + "/shadows.csv");
    ASSERT_EQ(csv.rows.size(), 2u) << readFile(dir + "/shadows.csv");
    const double coarseError = csv.value(coarse, "mean_error");
    const double fineError = csv.value(fine, "mean_error");
    EXPECT_GT(coarseError, 0.0);
    EXPECT_LT(fineError, coarseError) << "coarse " << coarseError << ", fine " << fineError;
    EXPECT_LT(csv.value(fine, "wrong_share"), 0.02);
    EXPECT_GT(csv.value(fine, "shadow_ms"), 0.0);
    EXPECT_GT(csv.value(fine, "forward_ms"), 0.0);
    // Three 2048^2 cascades of 32-bit depth.
    EXPECT_GE(csv.value(fine, "bytes"), 3.0 * 2048 * 2048 * 4);
    EXPECT_NE(readFile(dir + "/shadows.gp").find("Pareto front"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir + "/shadows.md"));
}

TEST(BenchShadows, UnknownConfigurationIsAUsageError) {
    CommandResult r =
        runCliphud("bench shadows --only no-such-row --out " + freshDir("bench_shadows_none"),
                   "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("matches no configuration"), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test
