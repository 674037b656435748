// `cliphud bench lights` end to end at a tiny size: it writes its four files, each lamp count
// has a clustered and a plain row, the clustered image equals the plain loop's, and the plain
// loop's frame grows with the lamps while the light-cull pass runs only in the clustered rows.

#include "tests/support/bench_csv.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

std::vector<std::vector<std::string>> csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::istringstream cellsIn(line);
        for (std::string cell; std::getline(cellsIn, cell, ',');) {
            cells.push_back(cell);
        }
        rows.push_back(cells);
    }
    return rows;
}

TEST(BenchLights, TinyRunWritesFilesAndClusteredEqualsPlain) {
    const std::string dir = freshDir("bench_lights");
    CommandResult r = runCliphud("bench lights --size 64x36 --frames 4 --lamps 16,512 --out " + dir,
                                 "env -u DISPLAY -u WAYLAND_DISPLAY");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("clock "), std::string::npos) << r.out;
    const auto rows = csv(readFile(dir + "/lights.csv"));
    ASSERT_EQ(rows.size(), 5u) << readFile(dir + "/lights.csv");
    const std::vector<std::string>& h = rows[0];
    auto col = [&](const std::vector<std::string>& row, const std::string& name) {
        for (std::size_t i = 0; i < h.size() && i < row.size(); ++i) {
            if (h[i] == name) {
                return row[i];
            }
        }
        ADD_FAILURE() << "no column " << name;
        return std::string();
    };
    // Rows: 16 clustered, 16 plain, 512 clustered, 512 plain.
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const bool clustered = col(rows[i], "mode") == "clustered";
        EXPECT_EQ(clustered, i % 2 == 1);
        EXPECT_EQ(col(rows[i], "light_cull_ran"), clustered ? "1" : "0");
        EXPECT_GT(std::stod(col(rows[i], "frame_ms")), 0.0);
        EXPECT_EQ(std::stod(col(rows[i], "cluster_bytes")) > 0.0, clustered);
        if (clustered) {
            EXPECT_LT(std::stod(col(rows[i], "max_relative_difference")), 1e-5);
        }
    }
    EXPECT_GT(std::stod(col(rows[4], "forward_ms")), std::stod(col(rows[2], "forward_ms")))
        << "the plain loop over 512 lamps costs more than over 16";
    EXPECT_GT(std::stod(col(rows[3], "light_bytes")), std::stod(col(rows[1], "light_bytes")));
    EXPECT_NE(readFile(dir + "/lights.gp").find("logscale"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir + "/lights.md"));
    if (runShell("command -v gnuplot").exitCode == 0) {
        EXPECT_TRUE(std::filesystem::exists(dir + "/lights.png"));
    }
}

} // namespace
} // namespace cliphud::test
