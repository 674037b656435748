// `cliphud info` lists the instanced nodes and their instances and counts every instance's
// triangles; the --stats file shows the instances drawn and the instance buffer only for a
// scene that has them.

#include "tests/support/gltf_samples.h"
#include "tests/support/read_file.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>
#include <string>

namespace cliphud::test {
namespace {

const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// One triangle on node "row" drawn three times, the last instance mirrored in x.
std::string instancedGltf() {
    GltfBuilder b;
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int mesh = b.addMesh({{"attributes", {{"POSITION", pos}}}});
    int t = b.addFloats({-2, 0, 0, 0, 0, 0, 2, 0, 0}, "VEC3");
    int s = b.addFloats({1, 1, 1, 1, 1, 1, -1, 1, 1}, "VEC3");
    b.addRootNode(
        {{"name", "row"},
         {"mesh", mesh},
         {"translation", {0, 0, -6}},
         {"extensions",
          {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", t}, {"SCALE", s}}}}}}}});
    b.doc()["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
    return b.gltf().dump();
}

TEST(InstancingInfo, ListsInstancedNodesAndCountsTheirTriangles) {
    const std::string dir = freshDir("instancing_info");
    writeText(dir + "/row.gltf", instancedGltf());
    CommandResult r = runCliphud("info " + dir + "/row.gltf", kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("3 triangles drawn"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("instancing: 1 node, 3 instances"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("row"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("3 instances (1 mirrored)"), std::string::npos) << r.out;
    EXPECT_EQ(r.err.find("ignored"), std::string::npos) << r.err;

    writeText(dir + "/tri.gltf", triangleGltf().dump());
    CommandResult plain = runCliphud("info " + dir + "/tri.gltf", kNoDisplay);
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_EQ(plain.out.find("\ninstancing:"), std::string::npos) << plain.out;
}

TEST(InstancingInfo, StatsShowInstancesOnlyWhereThereAreSome) {
    const std::string dir = freshDir("instancing_stats");
    writeText(dir + "/row.gltf", instancedGltf());
    writeText(dir + "/tri.gltf", triangleGltf().dump());
    for (const char* name : {"row", "tri"}) {
        CommandResult r = runCliphud("render " + dir + "/" + name + ".gltf --size 64x36 --stats " +
                                         dir + "/" + name + ".json",
                                     kNoDisplay);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const auto row = nlohmann::json::parse(readFile(dir + "/row.json"));
    const auto& frame = row["frames"][0];
    EXPECT_EQ(frame["draws"]["instances"], 3) << frame["draws"].dump();
    EXPECT_GT(frame["instanceBytes"].get<long>(), 0);
    const auto tri = nlohmann::json::parse(readFile(dir + "/tri.json"));
    EXPECT_FALSE(tri["frames"][0]["draws"].contains("instances"));
    EXPECT_FALSE(tri["frames"][0].contains("instanceBytes"));
}

} // namespace
} // namespace cliphud::test
