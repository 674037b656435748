// Skins and morph targets through the binary: `cliphud info` lists them, and the stats file
// shows the deform pass and its work in a scene that has them and nothing of it in one that
// has not.

#include "tests/support/deform_samples.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <fstream>

namespace cliphud::test {
namespace {

const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

std::string write(const std::string& dir, const std::string& name, const GltfBuilder& b) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << b.gltf().dump();
    return path;
}

TEST(DeformCli, InfoListsSkinsAndMorphTargets) {
    const std::string dir = freshDir("deform_info");
    GltfBuilder skinned = skinnedQuad(30.0f);
    skinned.doc()["skins"][0]["name"] = "arm rig";
    CommandResult r = runCliphud("info " + write(dir, "skinned.gltf", skinned), kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("skins: 1\n  arm rig          2 joints, skins 1 node\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("morph targets: 0 meshes\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("yes deform            1 skinned primitive (4 vertices)"),
              std::string::npos)
        << r.out;

    GltfBuilder morphed = morphedQuad(0.5f);
    morphed.doc()["meshes"][0]["name"] = "face";
    r = runCliphud("info " + write(dir, "morphed.gltf", morphed), kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(
        r.out.find("skins: 0\nmorph targets: 1 mesh\n  face             1 targets (POSITION)\n"),
        std::string::npos)
        << r.out;

    r = runCliphud("info", kNoDisplay);
    EXPECT_NE(r.out.find("no  deform            no skins or morph targets"), std::string::npos)
        << r.out;
}

TEST(DeformCli, StatsShowTheDeformPassOnlyWhereItRuns) {
    const std::string dir = freshDir("deform_stats");
    const std::string scene = write(dir, "skinned.gltf", skinnedQuad(45.0f));
    CommandResult r =
        runCliphud("render " + scene + " --size 64x64 --frames 2 --stats " + dir + "/skinned.json",
                   kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json doc = nlohmann::json::parse(std::ifstream(dir + "/skinned.json"));
    for (const nlohmann::json& f : doc["frames"]) {
        EXPECT_EQ(f["passes"][0]["name"], "deform");
        EXPECT_TRUE(f["passes"][0]["ran"].get<bool>());
        EXPECT_EQ(f["deform"]["draws"], 1);
        EXPECT_EQ(f["deform"]["vertices"], 4);
        EXPECT_GT(f["deform"]["bufferBytes"].get<int>(), 0);
    }

    r = runCliphud("render --size 64x36 --frames 1 --stats " + dir + "/plain.json", kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    doc = nlohmann::json::parse(std::ifstream(dir + "/plain.json"));
    EXPECT_FALSE(doc["frames"][0].contains("deform"));
    // The first frame prefilters the environment, draws the sun's shadows, then the scene; no
    // deform pass before any of them.
    EXPECT_EQ(doc["frames"][0]["passes"][0]["name"], "env-prefilter");
    EXPECT_EQ(doc["frames"][0]["passes"][1]["name"], "shadow-cascades");
    EXPECT_EQ(doc["frames"][0]["passes"][2]["name"], "forward");
}

} // namespace
} // namespace cliphud::test
