// `cliphud bench tracking` end to end on the 20 Hz position-only feed and short paths: it
// writes its files, every configuration has a row per path and a pooled row, and the numbers
// behave as the feed's timing says they must: a delay of at least one sample interval
// interpolates where no delay extrapolates (less error at the shown time, fewer frames
// extrapolated, a smoother marker), the delay costs error at now, and a limit shorter than the
// outage leaves the marker further off across it.

#include "tests/support/bench_csv.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace cliphud::test {
namespace {

std::string row(const std::string& delay, const std::string& limit, const std::string& path) {
    return "20 Hz positions, delay " + delay + ", extrapolation " + limit + ", " + path;
}

TEST(BenchTracking, TwentyHertzRunWritesFilesAndTheDelayInterpolates) {
    const std::string dir = freshDir("bench_tracking");
    CommandResult r =
        runCliphud("bench tracking --seconds 12 --only '20 Hz positions' --out " + dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("## The delay against the feed's rate"), std::string::npos) << r.out;
    const BenchCsv csv = readBenchCsv(dir + "/tracking.csv");
    // 6 delays x 4 limits, each with 3 paths and the pooled row.
    EXPECT_EQ(csv.rows.size(), 6u * 4u * 4u);
    for (const auto& [name, cells] : csv.rows) {
        for (const char* column :
             {"mean_error_m", "p99_error_m", "max_error_m", "mean_error_now_m",
              "extrapolated_share", "p99_acceleration_m_s2", "outage_max_error_m"}) {
            const double v = csv.value(name, column);
            EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << name << " " << column << " " << v;
        }
        EXPECT_LE(csv.value(name, "extrapolated_share"), 1.0) << name;
        EXPECT_GT(csv.value(name, "frames"), 300.0) << name;
        // At least the outage's 20 messages were lost.
        EXPECT_GE(csv.value(name, "lost"), 20.0) << name;
        EXPECT_LT(csv.value(name, "lost"), csv.value(name, "messages")) << name;
    }
    for (const char* path : {"all", "curves", "lane change", "stop and go"}) {
        for (const char* delay : {"0.05", "0.1"}) {
            EXPECT_LT(csv.value(row(delay, "1", path), "p99_error_m"),
                      csv.value(row("0", "1", path), "p99_error_m"))
                << path << ", delay " << delay;
            EXPECT_LT(csv.value(row(delay, "1", path), "extrapolated_share"),
                      csv.value(row("0", "1", path), "extrapolated_share"))
                << path << ", delay " << delay;
        }
    }
    // No delay: nearly every frame is past the newest sample. One interval and more: few.
    EXPECT_GT(csv.value(row("0", "1", "all"), "extrapolated_share"), 0.5);
    EXPECT_LT(csv.value(row("0.1", "1", "all"), "extrapolated_share"), 0.1);
    EXPECT_LT(csv.value(row("0.1", "1", "all"), "p99_acceleration_m_s2"),
              csv.value(row("0", "1", "all"), "p99_acceleration_m_s2"));
    // What the delay costs: the truth has moved on by about speed x delay.
    EXPECT_GT(csv.value(row("0.2", "1", "all"), "mean_error_now_m"),
              csv.value(row("0.05", "1", "all"), "mean_error_now_m") + 1.0);
    // A limit shorter than the outage stops the marker while the car drives on.
    EXPECT_GT(csv.value(row("0.1", "0.25", "all"), "outage_max_error_m"),
              2.0 * csv.value(row("0.1", "1", "all"), "outage_max_error_m"));
    EXPECT_NE(readFile(dir + "/tracking.gp").find("multiplot"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir + "/tracking.md"));
    if (runShell("command -v gnuplot").exitCode == 0) {
        EXPECT_TRUE(std::filesystem::exists(dir + "/tracking.png"));
    }
}

TEST(BenchTracking, OnlyThatMatchesNothingIsAUsageError) {
    CommandResult r =
        runCliphud("bench tracking --only 'no such rate' --out " + freshDir("bench_tracking_none"));
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("matches no configuration"), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test
