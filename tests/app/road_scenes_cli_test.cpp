// The road scenes as a user opens them: assets/scenes/wet_road.gltf calls for screen-space
// reflections and dry_road.gltf for none (`cliphud info`), and `cliphud` without a SCENE is the
// wet road file itself: the same report, the same warnings, the same picture byte for byte.

#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

std::string scenePath(const std::string& file) {
    return (std::filesystem::path(CLIPHUD_GOLDEN_DIR).parent_path().parent_path() / "assets" /
            "scenes" / file)
        .string();
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// `text` with every occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}

std::vector<char> bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RoadScenesCli, TheWetRoadRunsReflectionPassesAndTheDryRoadNone) {
    CommandResult wet = runCliphud("info " + shellQuote(scenePath("wet_road.gltf")), kNoDisplay);
    ASSERT_EQ(wet.exitCode, 0) << wet.err;
    EXPECT_TRUE(has(wet.out, "yes hiz-build")) << wet.out;
    EXPECT_TRUE(has(wet.out, "yes ssr-trace")) << wet.out;
    EXPECT_TRUE(has(wet.out, "yes ssr-composite")) << wet.out;
    EXPECT_TRUE(has(wet.out, "'wet asphalt' (roughness 0.12)")) << wet.out;

    CommandResult dry = runCliphud("info " + shellQuote(scenePath("dry_road.gltf")), kNoDisplay);
    ASSERT_EQ(dry.exitCode, 0) << dry.err;
    EXPECT_TRUE(has(dry.out, "dry asphalt")) << dry.out;
    for (const char* pass : {"hiz-build", "ssr-trace", "ssr-resolve", "ssr-composite",
                             "ssr-history", "forward-planar"}) {
        EXPECT_TRUE(has(dry.out, std::string("no  ") + pass)) << pass << "\n" << dry.out;
        EXPECT_FALSE(has(dry.out, std::string("yes ") + pass)) << pass << "\n" << dry.out;
    }
    EXPECT_TRUE(has(dry.out, "no used material is reflective")) << dry.out;
    // The rest is the same road: the same nodes, traffic and tracked objects.
    for (const char* line :
         {"nodes: 34\n", "tracked objects: 5\n", "0 traffic          20.00 s", "triangles drawn"}) {
        EXPECT_TRUE(has(wet.out, line)) << line << "\n" << wet.out;
        EXPECT_TRUE(has(dry.out, line)) << line << "\n" << dry.out;
    }
}

TEST(RoadScenesCli, WithoutASceneCliphudOpensTheWetRoadFile) {
    const std::string file = scenePath("wet_road.gltf");
    CommandResult builtIn = runCliphud("info", kNoDisplay);
    CommandResult opened = runCliphud("info " + shellQuote(file), kNoDisplay);
    ASSERT_EQ(builtIn.exitCode, 0) << builtIn.err;
    ASSERT_EQ(opened.exitCode, 0) << opened.err;
    // Only the name differs: the embedded copy is called "wet_road.gltf (built in)".
    EXPECT_EQ(replaced(builtIn.out, "wet_road.gltf (built in)", file), opened.out);
    // The file by name warns about the extensions this build ignores (clear coat and glass,
    // until they are drawn), and about nothing else; the built-in scene keeps quiet about them.
    EXPECT_EQ(builtIn.err, "");
    std::string warnings = opened.err;
    for (std::size_t at = 0; at < warnings.size();) {
        std::size_t end = warnings.find('\n', at);
        std::string line = warnings.substr(at, end - at);
        EXPECT_TRUE(has(line, "cliphud: warning: " + file + ": uses extensions that are ignored: "))
            << line;
        at = end == std::string::npos ? warnings.size() : end + 1;
    }
    EXPECT_TRUE(has(builtIn.out, "scene: wet_road.gltf (built in)\n")) << builtIn.out;

    const std::string dir = freshDir("road_scenes_built_in");
    CommandResult a =
        runCliphud("render --size 96x54 --frames 2 --fps 4 --out " + dir + "/builtin", kNoDisplay);
    CommandResult b = runCliphud("render " + shellQuote(file) +
                                     " --size 96x54 --frames 2 --fps 4 --out " + dir + "/file",
                                 kNoDisplay);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    ASSERT_EQ(b.exitCode, 0) << b.err;
    for (const char* frame : {"/frame_00000.png", "/frame_00001.png"}) {
        std::vector<char> builtInPng = bytes(dir + "/builtin" + frame);
        EXPECT_FALSE(builtInPng.empty()) << frame;
        EXPECT_TRUE(builtInPng == bytes(dir + "/file" + frame)) << frame << " differs";
    }
}

TEST(RoadScenesCli, TheBuiltInSceneHasTheFilesOneGltfScene) {
    CommandResult first = runCliphud("info --scene 0", kNoDisplay);
    EXPECT_EQ(first.exitCode, 0) << first.err;
    EXPECT_TRUE(has(first.out, "0 wet road")) << first.out;
    EXPECT_EQ(runCliphud("info --strict", kNoDisplay).exitCode, 0);
    CommandResult second = runCliphud("info --scene 1", kNoDisplay);
    EXPECT_EQ(second.exitCode, 2);
    EXPECT_TRUE(has(second.err, "cliphud: error: --scene 1: wet_road.gltf (built in): there is no "
                                "scene 1"))
        << second.err;
}

} // namespace
} // namespace cliphud::test
