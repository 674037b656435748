// `cliphud bench ibl` end to end on a tiny sweep: it writes its four files, and what it measures
// behaves as the prefilter should against the brute-force reference (more specular samples, less
// error; the irradiance map keeps the small bright sun that nine SH coefficients smear).

#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// CSV rows by their quoted name: the columns after the name.
std::map<std::string, std::vector<std::string>> csvRows(const std::string& text,
                                                        std::vector<std::string>& header) {
    std::map<std::string, std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string name;
        std::size_t pos = 0;
        if (!first) {
            const std::size_t close = line.find('"', 1);
            name = line.substr(1, close - 1);
            pos = close + 2;
            cells.push_back(name);
        }
        std::istringstream rest(line.substr(pos));
        for (std::string cell; std::getline(rest, cell, ',');) {
            cells.push_back(cell);
        }
        if (first) {
            header = cells;
            first = false;
        } else {
            rows[name] = cells;
        }
    }
    return rows;
}

double column(const std::vector<std::string>& header, const std::vector<std::string>& row,
              const std::string& name) {
    for (std::size_t i = 0; i < header.size() && i < row.size(); ++i) {
        if (header[i] == name) {
            return std::stod(row[i]);
        }
    }
    ADD_FAILURE() << "no column " << name;
    return 0.0;
}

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
    std::vector<std::string> header;
    const auto rows = csvRows(readText(dir + "/ibl.csv"), header);
    ASSERT_EQ(rows.size(), 3u) << readText(dir + "/ibl.csv");
    const auto& few = rows.at("sun: 8 samples, face 128, 6 mips, sh");
    const auto& many = rows.at("sun: 256 samples, face 128, 6 mips, sh");
    const auto& map = rows.at("sun: 64 samples, face 128, 6 mips, map");
    const double fewError = column(header, few, "specular_log_rmse");
    const double manyError = column(header, many, "specular_log_rmse");
    EXPECT_GT(fewError, 0.0);
    EXPECT_LT(manyError, 0.8 * fewError) << "8 samples " << fewError << ", 256: " << manyError;
    EXPECT_LT(column(header, map, "irradiance_log_rmse"),
              column(header, few, "irradiance_log_rmse"));
    EXPECT_GT(column(header, many, "prefilter_ms"), 0.0);
    EXPECT_GT(column(header, many, "bytes"), 6.0 * 128 * 128 * 8);
    EXPECT_NE(readText(dir + "/ibl.gp").find("Pareto front"), std::string::npos);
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
