// Choosing what of a file is shown, end to end: `--scene N` (view, render, info), `--animation
// N|all`, `--set scene.variant=N`, and what `cliphud info` lists of scenes, animations and
// variants.

#include "app/io/png_file.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

using nlohmann::json;

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

// A centred, double-sided quad at the origin, red ("paint" green in variant "racing"), seen by a
// camera at z = 3. Scene 0 "yard" holds the quad and the camera; scene 1 "empty" only the
// camera, and is the default. Animation 0 "drive" takes the quad 50 m to the side by t = 1 s;
// animation 1 "blink" turns the empty "lamp" node.
std::string writeYard(const std::string& dir) {
    GltfBuilder b;
    b.doc()["extensionsUsed"] = {"KHR_materials_variants"};
    b.doc()["extensions"] = {
        {"KHR_materials_variants", {{"variants", {{{"name", "racing"}}, {{"name", "rally"}}}}}}};
    auto flat = [&](const char* name, float r, float g) {
        return b.add("materials",
                     {{"name", name},
                      {"pbrMetallicRoughness",
                       {{"baseColorFactor", {r, g, 0.0, 1.0}}, {"metallicFactor", 0.0}}},
                      {"doubleSided", true}});
    };
    int red = flat("red", 1, 0);
    int green = flat("green", 0, 1);
    json prim = {
        {"attributes",
         {{"POSITION", b.addFloats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3")}}},
        {"indices", b.addIndices({0, 1, 2, 0, 2, 3})},
        {"material", red},
        {"extensions",
         {{"KHR_materials_variants", {{"mappings", {{{"material", green}, {"variants", {0}}}}}}}}}};
    int quad = b.add("nodes", {{"name", "quad"}, {"mesh", b.addMesh(prim)}});
    b.add("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
    int cam = b.add("nodes", {{"name", "cam"}, {"camera", 0}, {"translation", {0, 0, 3}}});
    int lamp = b.add("nodes", {{"name", "lamp"}});
    b.doc()["scenes"] = {{{"name", "yard"}, {"nodes", {quad, cam, lamp}}},
                         {{"name", "empty"}, {"nodes", {cam}}}};
    b.doc()["scene"] = 1;
    int times = b.addFloats({0, 2}, "SCALAR");
    int away = b.addFloats({0, 0, 0, 100, 0, 0}, "VEC3");
    int turn = b.addFloats({0, 0, 0, 1, 0, 1, 0, 0}, "VEC4");
    b.add(
        "animations",
        {{"name", "drive"},
         {"samplers", {{{"input", times}, {"output", away}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", quad}, {"path", "translation"}}}}}}});
    b.add("animations",
          {{"name", "blink"},
           {"samplers", {{{"input", times}, {"output", turn}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", lamp}, {"path", "rotation"}}}}}}});
    std::ofstream(dir + "/yard.gltf") << b.gltf().dump();
    return dir + "/yard.gltf";
}

TEST(SceneChoiceCli, InfoListsScenesAnimationsAndVariants) {
    std::string yard = writeYard(freshDir("choice_info"));
    CommandResult r = runCliphud("info --scene 0 " + yard, kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    for (const char* line :
         {"scenes: 2 (showing 0)\n", "  0 yard             3 nodes, shown\n",
          "  1 empty            1 nodes, default\n", "animations: 2 (2.00 s), all play\n",
          "  0 drive            2.00 s, 1 channels, plays\n",
          "  1 blink            2.00 s, 1 channels, plays\n",
          "variants: 2 (KHR_materials_variants; showing the default materials)\n", "  0 racing\n",
          "  1 rally\n"}) {
        EXPECT_NE(r.out.find(line), std::string::npos) << line << "in:\n" << r.out;
    }
    CommandResult one =
        runCliphud("info --scene 0 --animation 1 --set scene.variant=0 " + yard, kNoDisplay);
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_NE(one.out.find("  0 drive            2.00 s, 1 channels\n"), std::string::npos)
        << one.out;
    EXPECT_NE(one.out.find("  1 blink            2.00 s, 1 channels, plays\n"), std::string::npos);
    EXPECT_NE(one.out.find("showing variant 0)"), std::string::npos) << one.out;
    CommandResult byDefault = runCliphud("info " + yard, kNoDisplay);
    EXPECT_NE(byDefault.out.find("  1 empty            1 nodes, default, shown\n"),
              std::string::npos)
        << byDefault.out;
    EXPECT_NE(byDefault.out.find("nodes: 1\n"), std::string::npos) << byDefault.out;
}

TEST(SceneChoiceCli, ASceneTheFileDoesNotHaveIsOneLineNamingTheFileAndTheCount) {
    std::string dir = freshDir("choice_bad_scene");
    std::string yard = writeYard(dir);
    for (const std::string& command :
         std::vector<std::string>{"info --scene 5 ", "render --out " + dir + "/o --scene 5 ",
                                  "view --frames 1 --scene 5 "}) {
        CommandResult r = runCliphud(command + yard, kNoDisplay);
        EXPECT_EQ(r.exitCode, 2) << command << r.err;
        EXPECT_EQ(r.err, "cliphud: error: --scene 5: " + yard +
                             ": there is no scene 5; the file has 2 scenes (0..1)\n")
            << command;
    }
    // The built-in scene is the wet road file, which has one glTF scene.
    CommandResult builtIn = runCliphud("info --scene 1", kNoDisplay);
    EXPECT_EQ(builtIn.exitCode, 2);
    EXPECT_NE(builtIn.err.find("--scene 1: wet_road.gltf (built in): there is no scene 1"),
              std::string::npos)
        << builtIn.err;
}

TEST(SceneChoiceCli, AnAnimationOrVariantTheFileDoesNotHaveIsAUsageError) {
    std::string yard = writeYard(freshDir("choice_bad_index"));
    CommandResult anim = runCliphud("info --animation 2 " + yard, kNoDisplay);
    EXPECT_EQ(anim.exitCode, 2);
    EXPECT_EQ(anim.err, "cliphud: error: --animation 2: " + yard + " has 2 animations (0..1)\n");
    CommandResult word = runCliphud("info --animation some " + yard, kNoDisplay);
    EXPECT_EQ(word.exitCode, 2);
    EXPECT_NE(word.err.find("--animation"), std::string::npos) << word.err;
    CommandResult variant = runCliphud("info --set scene.variant=2 " + yard, kNoDisplay);
    EXPECT_EQ(variant.exitCode, 2);
    EXPECT_EQ(variant.err, "cliphud: error: scene.variant=2: " + yard +
                               " has 2 KHR_materials_variants variants (0..1)\n");
}

// The centre pixel of DIR/NAME.
const std::uint8_t* centre(const Image& img) {
    return img.at(img.width / 2, img.height / 2);
}

bool reddish(const std::uint8_t* p) {
    return p[0] > 100 && p[1] < 60;
}
bool greenish(const std::uint8_t* p) {
    return p[1] > 100 && p[0] < 60;
}

TEST(SceneChoiceCli, OnlyTheChosenAnimationPlays) {
    std::string dir = freshDir("choice_animation");
    std::string yard = writeYard(dir);
    // Frame 1 is t = 1 s: "drive" has taken the quad 50 m away; "blink" leaves it where it is.
    std::string render =
        "render --scene 0 --size 32x32 --frames 2 --fps 1 " + yard + " --out " + dir;
    ASSERT_EQ(runCliphud(render + "/all", kNoDisplay).exitCode, 0);
    ASSERT_EQ(runCliphud(render + "/blink --animation 1", kNoDisplay).exitCode, 0);
    ASSERT_EQ(runCliphud(render + "/drive --animation 0", kNoDisplay).exitCode, 0);
    EXPECT_TRUE(reddish(centre(readPng(dir + "/all/frame_00000.png"))));
    EXPECT_FALSE(reddish(centre(readPng(dir + "/all/frame_00001.png"))));
    EXPECT_TRUE(reddish(centre(readPng(dir + "/blink/frame_00001.png"))));
    EXPECT_FALSE(reddish(centre(readPng(dir + "/drive/frame_00001.png"))));
}

TEST(SceneChoiceCli, TheVariantComesFromSet) {
    std::string dir = freshDir("choice_variant");
    std::string yard = writeYard(dir);
    std::string render = "render --scene 0 --size 32x32 " + yard + " --out " + dir;
    ASSERT_EQ(runCliphud(render + "/default", kNoDisplay).exitCode, 0);
    ASSERT_EQ(runCliphud(render + "/racing --set scene.variant=0", kNoDisplay).exitCode, 0);
    ASSERT_EQ(runCliphud(render + "/rally --set scene.variant=1", kNoDisplay).exitCode, 0);
    EXPECT_TRUE(reddish(centre(readPng(dir + "/default/frame_00000.png"))));
    EXPECT_TRUE(greenish(centre(readPng(dir + "/racing/frame_00000.png"))));
    EXPECT_TRUE(reddish(centre(readPng(dir + "/rally/frame_00000.png")))); // maps nothing
}

TEST(SceneChoiceCli, TheVariantByItsName) {
    std::string dir = freshDir("choice_variant_name");
    std::string yard = writeYard(dir);
    std::string render = "render --scene 0 --size 32x32 " + yard + " --out " + dir;
    ASSERT_EQ(runCliphud(render + "/racing --variant racing", kNoDisplay).exitCode, 0);
    ASSERT_EQ(runCliphud(render + "/number --variant 0", kNoDisplay).exitCode, 0);
    // --variant wins over --set, as --animation does.
    ASSERT_EQ(
        runCliphud(render + "/none --set scene.variant=0 --variant none", kNoDisplay).exitCode, 0);
    EXPECT_TRUE(greenish(centre(readPng(dir + "/racing/frame_00000.png"))));
    EXPECT_TRUE(greenish(centre(readPng(dir + "/number/frame_00000.png"))));
    EXPECT_TRUE(reddish(centre(readPng(dir + "/none/frame_00000.png"))));
    CommandResult unknown = runCliphud("info --variant drift " + yard, kNoDisplay);
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_EQ(unknown.err, "cliphud: error: --variant drift: " + yard +
                               " has no such variant; it has racing, rally\n");
    CommandResult shown = runCliphud("info --variant rally " + yard, kNoDisplay);
    EXPECT_EQ(shown.exitCode, 0) << shown.err;
    EXPECT_NE(shown.out.find("showing variant 1)"), std::string::npos) << shown.out;
}

} // namespace
} // namespace cliphud::test
