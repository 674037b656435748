// Hysteresis beyond the two hard cases: the behind cone holds the entry side, the margin option
// it is built on, reset on invalid input, and use on batch output.

#include "expect.h"
#include "scenes.h"

#include "overlay/hysteresis.h"
#include "overlay/projection.h"
#include "overlay/projection_batch.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace cliphud::test {
namespace {

TEST(Hysteresis, InsideMarginGrowsAndShrinksTheInsideTest) {
    // 1.5 px beyond the right edge: outside; inside with a 2 px margin, at its real position.
    const glm::vec3 p{float(5.0 * 961.5 / 960.0), 0, -5};
    EXPECT_FALSE(projectAndClip(p, glUnit(), kFullHd).wasInside);
    ClipOptions grown;
    grown.insideMarginPx = 2;
    const ClipResult r = projectAndClip(p, glUnit(), kFullHd, grown);
    EXPECT_TRUE(r.wasInside);
    EXPECT_NEAR(r.screen.x, 1921.5f, 1e-2f);
    // 1.5 px inside: inside; outside with a -2 px margin, on the border.
    const glm::vec3 q{float(5.0 * 958.5 / 960.0), 0, -5};
    ClipOptions shrunk;
    shrunk.insideMarginPx = -2;
    EXPECT_TRUE(projectAndClip(q, glUnit(), kFullHd).wasInside);
    expectClip(projectAndClip(q, glUnit(), kFullHd, shrunk), {false, false, {1920, 540}, {1, 0}});
}

TEST(Hysteresis, BehindConeHoldsTheSideItWasEnteredFrom) {
    // A target behind the camera sweeps from left to right through the cone (radius 135 px of
    // mirror image, i.e. |x / w| * 960 <= 135 at w = -10, so |x| <= 1.40625).
    MarkerHysteresis state;
    std::vector<float> stableX, rawX;
    for (int i = 0; i <= 40; ++i) {
        const glm::vec3 target{0.2f * float(i - 20), 0.0f, 10.0f}; // x from -4 to 4
        rawX.push_back(projectAndClip(target, glUnit(), kFullHd).screen.x);
        stableX.push_back(projectAndClipStable(state, target, glUnit(), kFullHd).screen.x);
    }
    // Raw flips to the right edge as soon as x > 0 (i = 21).
    EXPECT_EQ(rawX[20], 960.0f); // exactly behind: bottom centre
    EXPECT_EQ(rawX[21], 1920.0f);
    // Stable: left edge until the target leaves the cone on the right (x = 1.6 at i = 28).
    for (int i = 0; i <= 27; ++i) {
        EXPECT_EQ(stableX[i], 0.0f) << i;
    }
    for (int i = 28; i <= 40; ++i) {
        EXPECT_EQ(stableX[i], 1920.0f) << i;
    }
}

TEST(Hysteresis, InvalidResultResetsState) {
    MarkerHysteresis state;
    projectAndClipStable(state, {0, 0, -5}, glUnit(), kFullHd);
    EXPECT_TRUE(state.primed && state.inside);
    const ClipResult r = projectAndClipStable(
        state, {std::numeric_limits<float>::quiet_NaN(), 0, 0}, glUnit(), kFullHd);
    EXPECT_FALSE(r.valid);
    EXPECT_FALSE(state.primed);
}

TEST(Hysteresis, WorksOnBatchOutput) {
    std::vector<glm::vec3> pts;
    for (int i = 0; i < 100; ++i) {
        pts.push_back({float(5.0 * (959.0 + 0.02 * i) / 960.0), 0, -5});
    }
    std::vector<float> sx(100), sy(100), dx(100), dy(100), depth(100);
    std::vector<std::uint8_t> flags(100);
    const ClipBatchOutput out{sx.data(), sy.data(),    dx.data(),
                              dy.data(), depth.data(), flags.data()};
    std::vector<MarkerHysteresis> batchStates(100), scalarStates(100);
    for (int frame = 0; frame < 3; ++frame) {
        for (auto& p : pts) {
            p.x *= frame % 2 == 0 ? 1.0002f : 1 / 1.0002f; // about +/-0.2 px
        }
        projectAndClipBatch(pts.data(), pts.size(), glUnit(), kFullHd, {}, out);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const ClipResult a =
                stabilise(batchStates[i], clipResultAt(out, i), pts[i], glUnit(), kFullHd);
            const ClipResult b = projectAndClipStable(scalarStates[i], pts[i], glUnit(), kFullHd);
            EXPECT_EQ(a.wasInside, b.wasInside);
            EXPECT_EQ(a.screen, b.screen);
        }
    }
}

TEST(Hysteresis, StateIsSmall) {
    EXPECT_LE(sizeof(MarkerHysteresis), 12u);
}

} // namespace
} // namespace cliphud::test
