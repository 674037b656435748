// `cliphud bench frame` end to end at a tiny size: it writes its files and a row per scene x
// size x objects x MSAA; each row lists its passes, whose times add up to the frame's; the HUD
// passes run only with tracked objects (the generated tracks file's and the scene's own), the
// MSAA resolve only with MSAA, the spot shadows and bloom only at night; bad lists are one line,
// exit code 2.

#include "tests/support/bench_csv.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

// The CSV as maps from column to cell; names and pass lists are quoted and hold commas.
std::vector<std::map<std::string, std::string>> readRows(const std::string& text) {
    std::vector<std::vector<std::string>> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells(1);
        bool quoted = false;
        for (char c : line) {
            if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                cells.emplace_back();
            } else {
                cells.back() += c;
            }
        }
        lines.push_back(cells);
    }
    std::vector<std::map<std::string, std::string>> rows;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        std::map<std::string, std::string> row;
        for (std::size_t c = 0; c < lines[0].size() && c < lines[i].size(); ++c) {
            row[lines[0][c]] = lines[i][c];
        }
        rows.push_back(row);
    }
    return rows;
}

std::map<std::string, double> passesOf(const std::string& list) {
    std::map<std::string, double> passes;
    std::istringstream in(list);
    for (std::string item; std::getline(in, item, ';');) {
        const std::size_t eq = item.find('=');
        passes[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
    }
    return passes;
}

TEST(BenchFrame, TinyGridWritesEveryConfigurationWithItsPasses) {
    const std::string dir = freshDir("bench_frame");
    const CommandResult r = runCliphud("bench frame --sizes 96x54 --objects 0,30 --msaa 1,4 "
                                       "--frames 3 --out " +
                                           dir,
                                       "env -u DISPLAY -u WAYLAND_DISPLAY");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("| day 96x54, 30 objects, msaa 4 | "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("day 1920x1080, 1000 objects, msaa 1: not measured"), std::string::npos)
        << r.out;
    for (const char* file : {"frame.csv", "frame.md", "frame.gp", "tracks_30.json"}) {
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
    }
    const auto rows = readRows(readFile(dir + "/frame.csv"));
    ASSERT_EQ(rows.size(), 8u) << readFile(dir + "/frame.csv");
    const std::string markdown = readFile(dir + "/frame.md");
    for (const auto& row : rows) {
        const std::string name = row.at("name");
        const auto passes = passesOf(row.at("pass_ms"));
        double sum = 0.0;
        for (const auto& [pass, ms] : passes) {
            sum += ms;
        }
        EXPECT_NEAR(sum, std::stod(row.at("frame_ms")), 0.01 + 0.01 * sum) << name;
        EXPECT_GT(std::stod(row.at("cpu_ms")), 0.0) << name;
        EXPECT_TRUE(passes.count("forward")) << name;
        EXPECT_TRUE(passes.count("ssr-trace")) << name << ": the wet road reflects";
        const bool objects = row.at("objects") == "30";
        // The generated 30 and the scene's own tracked nodes; none at all without the file.
        EXPECT_EQ(std::stoi(row.at("tracked")) > 30, objects) << name;
        EXPECT_EQ(std::stoi(row.at("tracked")) == 0, !objects) << name;
        EXPECT_EQ(passes.count("overlay") == 1, objects) << name;
        EXPECT_EQ(passes.count("msaa-resolve") == 1, row.at("msaa") == "4") << name;
        const bool night = row.at("scene") == "night";
        EXPECT_EQ(passes.count("shadow-spots") == 1, night) << name;
        EXPECT_EQ(passes.count("light-cull") == 1, night) << name;
        // The markdown row ends with the triangles the view drew, counted as in the CSV.
        const int triangles = std::stoi(row.at("triangles"));
        EXPECT_GT(triangles, 0) << name;
        const std::size_t at = markdown.find("| " + name + " | ");
        ASSERT_NE(at, std::string::npos) << name;
        const std::string line = markdown.substr(at, markdown.find('\n', at) - at);
        const std::string end = " | " + std::to_string(triangles) + " |";
        EXPECT_EQ(line.substr(line.size() - std::min(line.size(), end.size())), end) << line;
    }
}

TEST(BenchFrame, BadListsAreOneLineAndExitCode2) {
    const std::string dir = freshDir("bench_frame_bad");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--msaa 3", "--msaa: expected 1, 2, 4 or 8 samples, got '3'"},
        {"--scenes dusk", "--scenes: expected day and/or night, got 'dusk'"},
        {"--sizes 96", "--sizes: expected WIDTHxHEIGHT like 1280x720, got '96'"},
        {"--objects -5", "--objects: expected a whole number from 0 to 100000, got '-5'"},
        {"--only nothing-like-this", "--only 'nothing-like-this' matches no configuration"},
    };
    for (const auto& [options, message] : cases) {
        const CommandResult r = runCliphud("bench frame --out " + dir + " " + options,
                                           "env -u DISPLAY -u WAYLAND_DISPLAY");
        EXPECT_EQ(r.exitCode, 2) << options << "\n" << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << options << "\n" << r.err;
    }
}

} // namespace
} // namespace cliphud::test
