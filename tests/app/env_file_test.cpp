// --env FILE.hdr end to end: a good panorama lights the scene and `info` plans its prefilter; a
// bad one is one line naming the file and the problem, exit code 3 (as a bad scene file), on
// view, render and info, before any window or context. Test images are written here with
// stb_image_write (RLE-compressed Radiance, as most tools write it).

#include "app/exit_codes.h"
#include "app/io/hdr_file.h"
#include "app/io/png_file.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

void append(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    out->insert(out->end(), static_cast<unsigned char*>(data),
                static_cast<unsigned char*>(data) + size);
}

// A width x height image of one colour, as .hdr bytes.
std::vector<unsigned char> hdrBytes(int width, int height, float value) {
    std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3, value);
    std::vector<unsigned char> bytes;
    EXPECT_NE(stbi_write_hdr_to_func(append, &bytes, width, height, 3, rgb.data()), 0);
    return bytes;
}

std::string writeFile(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path;
}

TEST(EnvFile, DecodesAnEquirectangularPanorama) {
    FloatImage image = decodeHdr(hdrBytes(64, 32, 2.0f), "white.hdr");
    EXPECT_EQ(image.name, "white.hdr");
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 32);
    ASSERT_EQ(image.rgb.size(), 64u * 32u * 3u);
    EXPECT_FLOAT_EQ(image.rgb[0], 2.0f);
    EXPECT_FLOAT_EQ(image.rgb.back(), 2.0f);
}

TEST(EnvFile, RefusesWhatIsNotAnAcceptedPanorama) {
    std::vector<unsigned char> truncated = hdrBytes(64, 32, 1.0f);
    truncated.resize(truncated.size() / 2);
    // The first scanline's header (2, 2, width high byte, low byte) claiming another width.
    std::vector<unsigned char> broken = hdrBytes(64, 32, 1.0f);
    const std::string sizeLine = "-Y 32 +X 64\n";
    auto at = std::search(broken.begin(), broken.end(), sizeLine.begin(), sizeLine.end());
    ASSERT_NE(at, broken.end());
    *(at + std::ptrdiff_t(sizeLine.size()) + 3) = 63;
    const std::string text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 10 +X 20\n";
    const std::string huge = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8192 +X 16384\n";
    const std::vector<std::pair<std::vector<unsigned char>, std::string>> cases = {
        {{}, "x.hdr: empty file (expected a Radiance .hdr image)"},
        {encodePng(1, 1, 4, {255, 0, 0, 255}),
         "x.hdr: not a Radiance .hdr image (no #?RADIANCE or #?RGBE header)"},
        {hdrBytes(64, 64, 1.0f),
         "x.hdr: 64x64 is not an equirectangular panorama (width must be twice the height)"},
        {hdrBytes(4, 2, 1.0f), "x.hdr: 4x2 is outside the accepted sizes, 8x4 to 8192x4096"},
        {std::vector<unsigned char>(huge.begin(), huge.end()),
         "x.hdr: 16384x8192 is outside the accepted sizes, 8x4 to 8192x4096"},
        {std::vector<unsigned char>(text.begin(), text.end()),
         "x.hdr: cut off (20x10 texels need at least 120 bytes of scanlines)"},
        {truncated, "x.hdr: cut off (64x32 texels need at least 384 bytes of scanlines)"},
        {broken, "x.hdr: broken pixel data (the scanlines do not decode to 64x32 texels)"},
    };
    for (const auto& [bytes, message] : cases) {
        try {
            decodeHdr(bytes, "x.hdr");
            ADD_FAILURE() << "accepted: " << message;
        } catch (const BadInputError& e) {
            EXPECT_EQ(std::string(e.what()), message);
        }
    }
}

// stb_image takes a zero count as a dump of no bytes and reads past the end as zeros: both a zero
// count and a scanline cut off inside its runs would make it loop forever, so they are refused
// before it decodes.
TEST(EnvFile, RunLengthDataThatWouldNeverEndIsRefused) {
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n";
    std::vector<unsigned char> zeroCount(header.begin(), header.end());
    for (int row = 0; row < 8; ++row) {
        const std::vector<unsigned char> scanline = {2, 2, 0, 16, 0, 0, 0, 0, 0, 0, 0, 0};
        zeroCount.insert(zeroCount.end(), scanline.begin(), scanline.end());
    }
    std::vector<unsigned char> misleading = zeroCount;
    const std::string extra = "-Y \n";
    misleading.insert(misleading.begin() + 34, extra.begin(), extra.end());
    // A noisy image compresses to more than the least a scanline can take: cut to that least, the
    // file passes the size check and ends inside the runs of a scanline.
    std::vector<float> rgb(64 * 32 * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i) {
        rgb[i] = float((i * 7919) % 251) / 25.0f;
    }
    std::vector<unsigned char> noisy;
    ASSERT_NE(stbi_write_hdr_to_func(append, &noisy, 64, 32, 3, rgb.data()), 0);
    const std::string sizeLine = "-Y 32 +X 64\n";
    auto at = std::search(noisy.begin(), noisy.end(), sizeLine.begin(), sizeLine.end());
    ASSERT_NE(at, noisy.end());
    const std::size_t dataStart = std::size_t(at - noisy.begin()) + sizeLine.size();
    noisy.resize(dataStart + 32 * 12);
    const std::vector<std::pair<std::vector<unsigned char>, std::string>> cases = {
        {zeroCount, "x.hdr: broken run-length data in scanline 0 (a run of 0 where 16 texels are "
                    "left)"},
        {noisy, "x.hdr: cut off inside scanline 1"},
        // A header line that looks like the size line: the scanlines still start after the real
        // one.
        {misleading, "x.hdr: broken run-length data in scanline 0 (a run of 0 where 16 texels are "
                     "left)"},
    };
    for (const auto& [bytes, message] : cases) {
        try {
            decodeHdr(bytes, "x.hdr");
            ADD_FAILURE() << "accepted: " << message;
        } catch (const BadInputError& e) {
            EXPECT_EQ(std::string(e.what()), message);
        }
    }
}

TEST(EnvFile, AGoodFileLightsTheSceneAndInfoPlansItsPrefilter) {
    const std::string dir = freshDir("env_file_good");
    const std::string bright = writeFile(dir + "/bright.hdr", hdrBytes(64, 32, 8.0f));
    CommandResult info = runCliphud("info --env " + bright, kNoDisplay);
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("environment: " + bright + ", 64x32"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("yes env-prefilter     environment '" + bright + "' changed"),
              std::string::npos)
        << info.out;
    CommandResult none = runCliphud("info --set env.source=none", kNoDisplay);
    EXPECT_NE(none.out.find("no  env-prefilter     env.source=none: no environment"),
              std::string::npos)
        << none.out;

    // Without the HUD: at 64x36 its brackets (at least 20 px) would cover much of the picture.
    CommandResult lit = runCliphud("render --size 64x36 --set env.background=false --set "
                                   "overlay.enabled=false --env " +
                                       bright + " --out " + dir + "/lit",
                                   kNoDisplay);
    ASSERT_EQ(lit.exitCode, 0) << lit.err;
    CommandResult sky = runCliphud("render --size 64x36 --set env.background=false --set "
                                   "overlay.enabled=false --out " +
                                       dir + "/sky",
                                   kNoDisplay);
    ASSERT_EQ(sky.exitCode, 0) << sky.err;
    Image a = readPng(dir + "/lit/frame_00000.png");
    Image b = readPng(dir + "/sky/frame_00000.png");
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    long brighter = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        brighter += a.pixels[i + 1] > b.pixels[i + 1] + 8 ? 1 : 0;
    }
    EXPECT_GT(brighter, long(a.pixels.size() / 4 / 2)); // most of the scene, under 8x the light
}

TEST(EnvFile, ABadFileIsOneLineAndExitCode3OnEveryCommand) {
    const std::string dir = freshDir("env_file_bad");
    const std::string square = writeFile(dir + "/square.hdr", hdrBytes(32, 32, 1.0f));
    const std::string expected = "cliphud: error: " + square +
                                 ": 32x32 is not an equirectangular panorama (width must be "
                                 "twice the height)\n";
    for (const std::string& command :
         {std::string("info"), "render --out " + dir + "/out", std::string("view --frames 1")}) {
        CommandResult r = runCliphud(command + " --env " + square, kNoDisplay);
        EXPECT_EQ(r.exitCode, kExitBadInput) << command << ": " << r.err;
        EXPECT_EQ(r.err, expected) << command;
    }
    CommandResult missing = runCliphud("info --env " + dir + "/missing.hdr", kNoDisplay);
    EXPECT_EQ(missing.exitCode, kExitBadInput);
    EXPECT_EQ(missing.err,
              "cliphud: error: " + dir + "/missing.hdr: cannot open: No such file or directory\n");
}

} // namespace
} // namespace cliphud::test
