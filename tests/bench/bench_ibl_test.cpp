// `cliphud bench ibl` end to end on a tiny sweep: it writes its four files, and what it measures
// behaves as the prefilter should against the brute-force reference (more specular samples, less
// error; the irradiance map keeps the small bright sun that nine SH coefficients smear).

#include "tests/support/bench_csv.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

TEST(BenchIbl, TinySweepWritesFilesAndErrorFallsWithSamples) {
    const std::string dir = freshDir("bench_ibl");
    CommandResult r = runCliphud("bench ibl --quick --only 'sun: 8 samples, face 128, 6 mips, sh' "
                                 "--only 'sun: 256 samples, face 128, 6 mips, sh' "
                                 "--only 'sun: 64 samples, face 128, 6 mips, map' --out " +
                                     dir,
                                 "env -u DISPLAY -u WAYLAND_DISPLAY");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("Monte Carlo reference"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("clock "), std::string::npos) << r.out;
    const BenchCsv csv = readBenchCsv(dir + "/ibl.csv");
    ASSERT_EQ(csv.rows.size(), 3u) << readFile(dir + "/ibl.csv");
    const std::string few = "sun: 8 samples, face 128, 6 mips, sh";
    const std::string many = "sun: 256 samples, face 128, 6 mips, sh";
    const std::string map = "sun: 64 samples, face 128, 6 mips, map";
    const double fewError = csv.value(few, "specular_log_rmse");
    const double manyError = csv.value(many, "specular_log_rmse");
    EXPECT_GT(fewError, 0.0);
    EXPECT_LT(manyError, 0.8 * fewError) << "8 samples " << fewError << ", 256: " << manyError;
    EXPECT_LT(csv.value(map, "irradiance_log_rmse"), csv.value(few, "irradiance_log_rmse"));
    EXPECT_GT(csv.value(many, "prefilter_ms"), 0.0);
    EXPECT_GT(csv.value(many, "bytes"), 6.0 * 128 * 128 * 8);
    EXPECT_NE(readFile(dir + "/ibl.gp").find("Pareto front"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir + "/ibl.md"));
    if (runShell("command -v gnuplot").exitCode == 0) {
        EXPECT_TRUE(std::filesystem::exists(dir + "/ibl.png"));
    } else {
        EXPECT_NE(r.err.find("gnuplot is not installed"), std::string::npos) << r.err;
    }
}

TEST(BenchIbl, UnknownConfigurationIsAUsageError) {
    CommandResult r = runCliphud("bench ibl --only no-such-row --out " + freshDir("bench_ibl_none"),
                                 "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("matches no configuration"), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test
