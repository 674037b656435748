#include "tests/support/image_compare.h"

#include "app/io/png_file.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>
#include <cstdlib>
#include <unordered_set>

namespace cliphud::test {

ImageDifference compareImages(const Image& expected, const Image& actual) {
    ImageDifference d;
    d.sameSize = expected.width == actual.width && expected.height == actual.height &&
                 expected.pixels.size() == actual.pixels.size();
    if (!d.sameSize || expected.pixels.empty()) {
        return d;
    }
    double sum = 0.0;
    std::size_t over = 0;
    const std::size_t pixels = expected.pixels.size() / 4;
    for (std::size_t p = 0; p < pixels; ++p) {
        int pixelMax = 0;
        for (int c = 0; c < 3; ++c) {
            int diff = std::abs(int(expected.pixels[p * 4 + std::size_t(c)]) -
                                int(actual.pixels[p * 4 + std::size_t(c)]));
            pixelMax = std::max(pixelMax, diff);
            sum += diff;
        }
        d.maxChannel = std::max(d.maxChannel, pixelMax);
        over += pixelMax > 8 ? 1 : 0;
    }
    d.meanChannel = sum / double(pixels * 3);
    d.fractionOver = double(over) / double(pixels);
    return d;
}

Image diffImage(const Image& expected, const Image& actual) {
    Image out = expected;
    if (expected.pixels.size() != actual.pixels.size()) {
        return out;
    }
    for (std::size_t p = 0; p < out.pixels.size() / 4; ++p) {
        int pixelMax = 0;
        int grey = 0;
        for (int c = 0; c < 3; ++c) {
            pixelMax = std::max(pixelMax, std::abs(int(expected.pixels[p * 4 + std::size_t(c)]) -
                                                   int(actual.pixels[p * 4 + std::size_t(c)])));
            grey += expected.pixels[p * 4 + std::size_t(c)];
        }
        grey /= 6; // dimmed, so the red stands out
        bool differs = pixelMax > 0;
        out.pixels[p * 4 + 0] = std::uint8_t(differs ? std::min(255, 64 + pixelMax * 8) : grey);
        out.pixels[p * 4 + 1] = std::uint8_t(differs ? 0 : grey);
        out.pixels[p * 4 + 2] = std::uint8_t(differs ? 0 : grey);
        out.pixels[p * 4 + 3] = 255;
    }
    return out;
}

ImageVariety measureVariety(const Image& image) {
    ImageVariety v;
    std::unordered_set<std::uint32_t> colours;
    double sum = 0.0;
    double sumSq = 0.0;
    const std::size_t pixels = image.pixels.size() / 4;
    for (std::size_t p = 0; p < pixels; ++p) {
        const std::uint8_t* px = image.pixels.data() + p * 4;
        colours.insert(std::uint32_t(px[0]) | std::uint32_t(px[1]) << 8 |
                       std::uint32_t(px[2]) << 16);
        double luma = 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2];
        sum += luma;
        sumSq += luma * luma;
    }
    v.distinctColours = int(colours.size());
    if (pixels > 0) {
        double mean = sum / double(pixels);
        v.lumaStdDev = std::sqrt(std::max(0.0, sumSq / double(pixels) - mean * mean));
    }
    return v;
}

bool withinGoldenTolerance(const ImageDifference& d) {
    return d.sameSize && d.meanChannel <= 0.5 && d.fractionOver <= 0.005 && d.maxChannel <= 96;
}

void expectMatchesGolden(const std::filesystem::path& golden, const Image& actual,
                         const std::string& stem) {
    if (std::getenv("CLIPHUD_UPDATE_GOLDEN") != nullptr) {
        std::filesystem::create_directories(golden.parent_path());
        writePng(golden, actual);
        GTEST_SKIP() << "rewrote " << golden;
    }
    const Image expected = readPng(golden);
    const ImageDifference d = compareImages(expected, actual);
    if (withinGoldenTolerance(d)) {
        return;
    }
    const std::filesystem::path out = std::filesystem::path(CLIPHUD_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(out);
    writePng(out / (stem + "_actual.png"), actual);
    if (d.sameSize) {
        writePng(out / (stem + "_diff.png"), diffImage(expected, actual));
    }
    ADD_FAILURE() << "render differs from " << golden << ": mean " << d.meanChannel << ", max "
                  << d.maxChannel << ", pixels over 8: " << d.fractionOver * 100
                  << "%; actual and diff written to " << out;
}

} // namespace cliphud::test
