// A missing texture end to end: every command draws the file without it and says so in one
// warning naming the image; --strict (view, render, info) refuses the file instead, exit code 3.

#include "app/io/png_file.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

// DIR/car.gltf: a quad whose base colour texture is DIR/paint.png (written only when `withPng`).
std::string writeCar(const std::string& dir, bool withPng) {
    GltfBuilder b;
    int image = b.add("images", {{"uri", "paint.png"}});
    int tex = b.add("textures", {{"source", image}});
    int mat =
        b.add("materials", {{"pbrMetallicRoughness",
                             {{"baseColorTexture", {{"index", tex}}}, {"metallicFactor", 0.0}}},
                            {"doubleSided", true}});
    b.addRootNode({{"mesh", b.addQuadMesh(mat)}});
    std::ofstream(dir + "/car.gltf") << b.gltf().dump();
    if (withPng) {
        std::vector<unsigned char> png = encodePng(1, 1, 4, {255, 0, 0, 255});
        std::ofstream(dir + "/paint.png", std::ios::binary)
            .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    }
    return dir + "/car.gltf";
}

TEST(Strict, AMissingTextureIsAWarningAndTheFileIsDrawn) {
    std::string dir = freshDir("strict_missing_texture");
    std::string car = writeCar(dir, false);
    CommandResult r =
        runCliphud("render " + car + " --out " + dir + "/out --size 32x32", kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "cliphud: warning: " + car +
                         ": image 0 (paint.png) cannot be read: resource 'paint.png' cannot open: "
                         "No such file or directory; drawn without this texture\n");
    EXPECT_EQ(readPng(dir + "/out/frame_00000.png").width, 32);
    CommandResult info = runCliphud("info " + car, kNoDisplay);
    EXPECT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.err.find("image 0 (paint.png)"), std::string::npos) << info.err;
}

TEST(Strict, StrictTurnsTheWarningIntoExitCode3OnEveryCommand) {
    std::string dir = freshDir("strict_refuses");
    std::string car = writeCar(dir, false);
    // The viewer loads before it opens a window, so without a display it still gets to say it.
    for (const std::string& command :
         std::vector<std::string>{"info --strict ", "render --out " + dir + "/out --strict ",
                                  "view --frames 1 --strict "}) {
        CommandResult r = runCliphud(command + car, kNoDisplay);
        EXPECT_EQ(r.exitCode, 3) << command << ": " << r.err;
        EXPECT_NE(r.err.find("cliphud: warning: " + car + ": image 0 (paint.png) cannot be read"),
                  std::string::npos)
            << command << ": " << r.err;
        EXPECT_NE(r.err.find("cliphud: error: " + car +
                             ": 1 warning above, and --strict makes every warning an error\n"),
                  std::string::npos)
            << command << ": " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/frame_00000.png"));
}

TEST(Strict, StrictLoadsAFileThatGivesNoWarning) {
    std::string dir = freshDir("strict_clean");
    std::string car = writeCar(dir, true);
    CommandResult r = runCliphud("info --strict " + car, kNoDisplay);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(runCliphud("render --strict --out " + dir + "/out --size 16x16", kNoDisplay).exitCode,
              0); // the built-in scene gives no warning either
}

} // namespace
} // namespace cliphud::test
