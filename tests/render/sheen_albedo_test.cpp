// shaders/sheen_albedo_interface.h, the table of the KHR_materials_sheen lobe's directional
// albedo that forward.frag dims the base by, against the integral computed here another way
// (uniform in cos(theta) rather than theta, the whole circle in phi, double precision).

#include "shaders/sheen_albedo_interface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace cliphud::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
const float kTable[] = {SHEEN_ALBEDO_TABLE};

double charlie(double nDotH, double alpha) {
    double sin2 = std::max(1.0 - nDotH * nDotH, 0.0);
    return (2.0 + 1.0 / alpha) * std::pow(sin2, 0.5 / alpha) / (2.0 * kPi);
}

double albedo(double nDotV, double roughness) {
    double alpha = std::pow(std::max(roughness, double(SHEEN_MIN_ROUGHNESS)), 2.0);
    const double vx = std::sqrt(std::max(1.0 - nDotV * nDotV, 0.0));
    const int cosSteps = 400;
    const int phiSteps = 200;
    double sum = 0.0;
    for (int i = 0; i < cosSteps; ++i) {
        double ct = (i + 0.5) / cosSteps;
        double st = std::sqrt(1.0 - ct * ct);
        for (int j = 0; j < phiSteps; ++j) {
            double phi = 2.0 * kPi * (j + 0.5) / phiSteps;
            double hx = vx + st * std::cos(phi), hy = st * std::sin(phi), hz = nDotV + ct;
            double len = std::sqrt(hx * hx + hy * hy + hz * hz);
            double visibility = 1.0 / (4.0 * (ct + nDotV - ct * nDotV));
            sum += charlie(hz / len, alpha) * visibility * ct;
        }
    }
    return sum * (1.0 / cosSteps) * (2.0 * kPi / phiSteps);
}

TEST(SheenAlbedo, TableHoldsTheLobesDirectionalAlbedo) {
    constexpr int n = SHEEN_ALBEDO_SIZE;
    static_assert(sizeof(kTable) / sizeof(kTable[0]) == n * n, "a square table");
    for (int r = 0; r < n; ++r) {
        for (int m = 0; m < n; ++m) {
            double expected = std::min(albedo(double(m) / (n - 1), double(r) / (n - 1)), 1.0);
            EXPECT_NEAR(kTable[r * n + m], expected, 0.01 + 0.03 * expected)
                << "roughness " << double(r) / (n - 1) << " n.v " << double(m) / (n - 1);
        }
    }
}

TEST(SheenAlbedo, RougherSheenReflectsMoreFacingTheEyeAndTheRimMost) {
    constexpr int n = SHEEN_ALBEDO_SIZE;
    for (int r = 1; r < n; ++r) {
        EXPECT_GE(kTable[r * n + n - 1], kTable[(r - 1) * n + n - 1]) << r;
        for (int m = 1; m < n; ++m) {
            EXPECT_LE(kTable[r * n + m], kTable[r * n + m - 1]) << r << " " << m;
        }
    }
}

} // namespace
} // namespace cliphud::test
