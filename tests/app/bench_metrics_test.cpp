// The measures `cliphud bench ssr` reports: PSNR, SSIM and mean error on masked pixels, and the
// Pareto front of time against accuracy.

#include "app/bench/image_metrics.h"
#include "app/bench/pareto.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cliphud {
namespace {

Image solid(int w, int h, std::uint8_t v) {
    Image img;
    img.width = w;
    img.height = h;
    img.pixels.assign(std::size_t(w) * h * 4, v);
    return img;
}

PixelMask all(int w, int h) {
    PixelMask m(w, h);
    m.on.assign(m.on.size(), 1);
    return m;
}

TEST(ImageMetrics, IdenticalImagesAreAtTheCapAndSsimOne) {
    Image a = solid(16, 8, 90);
    EXPECT_EQ(psnr(a, a, all(16, 8)), kPsnrIdentical);
    EXPECT_DOUBLE_EQ(ssim(a, a, all(16, 8)), 1.0);
    EXPECT_EQ(meanAbsError(a, a, all(16, 8)), 0.0);
}

TEST(ImageMetrics, PsnrOfAConstantOffsetFollowsTheFormula) {
    Image a = solid(16, 8, 100);
    Image b = solid(16, 8, 110); // MSE 100
    EXPECT_NEAR(psnr(a, b, all(16, 8)), 10.0 * std::log10(255.0 * 255.0 / 100.0), 1e-9);
    EXPECT_DOUBLE_EQ(meanAbsError(a, b, all(16, 8)), 10.0);
}

TEST(ImageMetrics, OnlyMaskedPixelsCount) {
    Image a = solid(4, 4, 50);
    Image b = a;
    b.pixels[0] = 250; // pixel (0, 0) differs
    PixelMask m = all(4, 4);
    m.on[0] = 0;
    EXPECT_EQ(psnr(a, b, m), kPsnrIdentical);
    m.on[0] = 1;
    m.on[5] = 0;
    EXPECT_LT(psnr(a, b, m), 30.0);
    EXPECT_EQ(psnr(a, b, PixelMask(4, 4)), 0.0); // empty mask
}

TEST(ImageMetrics, SsimDropsWithNoiseAndStructure) {
    Image a = solid(32, 32, 128);
    Image noisy = a;
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> d(-60, 60);
    for (std::size_t i = 0; i < noisy.pixels.size(); i += 4) {
        const int v = 128 + d(rng);
        noisy.pixels[i] = noisy.pixels[i + 1] = noisy.pixels[i + 2] = std::uint8_t(v);
    }
    const double s = ssim(noisy, a, all(32, 32));
    EXPECT_LT(s, 0.5);
    EXPECT_GT(s, -1.0);
    // A smaller error gives a higher SSIM.
    Image milder = a;
    for (std::size_t i = 0; i < milder.pixels.size(); ++i) {
        milder.pixels[i] = std::uint8_t((int(noisy.pixels[i]) + 3 * 128) / 4);
    }
    EXPECT_GT(ssim(milder, a, all(32, 32)), s);
}

TEST(ImageMetrics, MismatchedSizesThrow) {
    EXPECT_THROW(psnr(solid(4, 4, 0), solid(4, 5, 0), all(4, 4)), std::invalid_argument);
}

TEST(Pareto, KeepsOnlyUndominatedRows) {
    //                 fast+bad  slow+good  slow+bad (dominated)  mid
    std::vector<double> cost{1.0, 4.0, 5.0, 2.0};
    std::vector<double> quality{10.0, 30.0, 20.0, 25.0};
    std::vector<bool> front = paretoFront(cost, quality);
    EXPECT_EQ(front, (std::vector<bool>{true, true, false, true}));
}

TEST(Pareto, TiesStayAndNanNeverCounts) {
    std::vector<double> cost{1.0, 1.0, NAN, 0.5};
    std::vector<double> quality{5.0, 5.0, 100.0, NAN};
    EXPECT_EQ(paretoFront(cost, quality), (std::vector<bool>{true, true, false, false}));
    EXPECT_THROW(paretoFront({1.0}, {}), std::invalid_argument);
}

} // namespace
} // namespace cliphud
