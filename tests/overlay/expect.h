#pragma once

// Assertion helpers shared by the overlay tests.

#include "overlay/projection.h"
#include "overlay/projection_baseline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cliphud::test {

constexpr float kPixelTolerance = 1e-3f;
constexpr float kUnitTolerance = 1e-6f;

inline bool allFinite(const ClipResult& r) {
    return std::isfinite(r.screen.x) && std::isfinite(r.screen.y) && std::isfinite(r.direction.x) &&
           std::isfinite(r.direction.y) && std::isfinite(r.depth);
}

// What projectAndClip must return. direction need not be unit: it is normalised here.
struct Expected {
    bool wasInside;
    bool behind;
    glm::vec2 screen;
    glm::dvec2 direction;
};

inline void expectClip(const ClipResult& r, const Expected& e) {
    EXPECT_TRUE(r.valid);
    EXPECT_TRUE(allFinite(r));
    EXPECT_EQ(r.wasInside, e.wasInside);
    EXPECT_EQ(r.behind, e.behind);
    EXPECT_NEAR(r.screen.x, e.screen.x, kPixelTolerance);
    EXPECT_NEAR(r.screen.y, e.screen.y, kPixelTolerance);
    const double length = std::hypot(e.direction.x, e.direction.y);
    EXPECT_NEAR(r.direction.x, e.direction.x / length, kUnitTolerance);
    EXPECT_NEAR(r.direction.y, e.direction.y / length, kUnitTolerance);
}

// The canonical invalid result: flags false, direction (0, 1), depth 0, screen at `place`.
inline void expectInvalid(const ClipResult& r, glm::vec2 place) {
    EXPECT_FALSE(r.valid);
    EXPECT_FALSE(r.wasInside);
    EXPECT_FALSE(r.behind);
    EXPECT_TRUE(allFinite(r));
    EXPECT_EQ(r.screen.x, place.x);
    EXPECT_EQ(r.screen.y, place.y);
    EXPECT_EQ(r.direction.x, 0.0f);
    EXPECT_EQ(r.direction.y, 1.0f);
    EXPECT_EQ(r.depth, 0.0f);
}

inline void expectBaseline(const BaselineResult& s, bool wasInside, glm::vec2 screen) {
    EXPECT_EQ(s.wasInside, wasInside);
    EXPECT_NEAR(s.screen.x, screen.x, kPixelTolerance);
    EXPECT_NEAR(s.screen.y, screen.y, kPixelTolerance);
}

} // namespace cliphud::test
