// scripts/make_street end to end: a small street is a glTF file cliphud opens as the generator
// says (instanced buildings, traffic and lamp posts, lamps with ranges, tracked cars in node
// extras, a driven camera), plans light culling and the wet road's reflection for, and renders
// with its tracked cars marked; bad arguments are one line and exit code 2.

#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace cliphud::test {
namespace {

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

CommandResult makeStreet(const std::string& args) {
    return runShell(shellQuote(CLIPHUD_MAKE_STREET) + " " + args);
}

TEST(StreetScene, ASmallStreetOpensAsGeneratedAndRendersWithItsMarkers) {
    const std::string dir = freshDir("street_scene");
    const std::string file = dir + "/street.glb";
    const CommandResult made =
        makeStreet("--length 120 --buildings 10 --vehicles 48 --lamps 20 " + file);
    ASSERT_EQ(made.exitCode, 0) << made.err;
    EXPECT_NE(made.out.find("120 m, 10 buildings, 48 vehicles, 20 lamps, "), std::string::npos)
        << made.out;
    const CommandResult info = runCliphud("info " + file, kNoDisplay);
    ASSERT_EQ(info.exitCode, 0) << info.err;
    // 3 building kinds, 4 paints of traffic (48 less the 6 tracked cars), the lamp posts.
    EXPECT_NE(info.out.find("instancing: 8 nodes, 72 instances"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("lights: 21\n  1 directional, 10 point, 10 spot"), std::string::npos)
        << info.out;
    EXPECT_NE(info.out.find("tracked objects: 6"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("light culling: yes, clustered"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("yes ssr-trace"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("0 drive"), std::string::npos) << info.out;
    // Cars and buildings have two coarser levels each (MSFT_lod): 7 instanced objects and the 6
    // tracked cars, with the generator's thresholds.
    EXPECT_NE(info.out.find("levels of detail: 13 objects, 39 levels (MSFT_lod); chosen each "
                            "frame from screen coverage"),
              std::string::npos)
        << info.out;
    EXPECT_NE(info.out.find("traffic red      0: mesh 10 down to 0.003, 1: mesh 14 down to "
                            "0.0004, 2: mesh 18"),
              std::string::npos)
        << info.out;
    // The generator's triangle count is the finest levels', the one cliphud counts.
    const std::size_t at = made.out.find(" lamps, ");
    const std::string triangles = made.out.substr(at + 8, made.out.find(' ', at + 8) - at - 8);
    EXPECT_NE(info.out.find("(55 primitives, " + triangles + " triangles drawn)"),
              std::string::npos)
        << info.out;

    const CommandResult r = runCliphud("render " + file +
                                           " --path scene --frames 2 --size "
                                           "160x90 --out " +
                                           dir + "/frames --markers " + dir +
                                           "/markers.jsonl --stats " + dir + "/stats.json",
                                       kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The far cars and buildings are drawn coarser: fewer triangles than the finest levels.
    std::ifstream statsFile(dir + "/stats.json");
    const nlohmann::json stats = nlohmann::json::parse(statsFile);
    const nlohmann::json& first = stats["frames"][0];
    EXPECT_GT(first["levelsOfDetail"]["objects"], 40) << first.dump();
    EXPECT_GT(first["levelsOfDetail"]["coarser"], 10) << first.dump();
    EXPECT_LT(first["draws"]["triangles"].get<long>(), std::stol(triangles)) << first.dump();
    std::ifstream markers(dir + "/markers.jsonl");
    std::string line;
    ASSERT_TRUE(std::getline(markers, line));
    int inside = 0;
    const nlohmann::json frame = nlohmann::json::parse(line);
    for (const auto& o : frame["objects"]) {
        inside += o["state"] == "inside" ? 1 : 0;
    }
    EXPECT_GE(inside, 3) << line; // the cars queued ahead in the camera's lanes
}

TEST(StreetScene, BadArgumentsAreOneLineAndExitCode2) {
    for (const std::string& args :
         {std::string("--length 10 x.glb"), std::string("--vehicles many x.glb"),
          std::string("--colour red x.glb"), std::string(""), std::string("a.glb b.glb")}) {
        const CommandResult r = makeStreet(args);
        EXPECT_EQ(r.exitCode, 2) << args;
        EXPECT_EQ(r.err.rfind("make_street: ", 0), 0u) << r.err;
    }
}

} // namespace
} // namespace cliphud::test
