// MotionTrack: interpolation, the Hermite curve, extrapolation limits and the hard cases of a
// feed's samples (out of order, repeated, one sample, NaN times).

#include "overlay/motion_track.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace cliphud {
namespace {

MotionSample sample(double t, glm::vec3 p, glm::vec3 v = glm::vec3(0.0f), bool hasV = false) {
    MotionSample s;
    s.time = t;
    s.position = p;
    s.velocity = v;
    s.hasVelocity = hasV;
    return s;
}

TEST(MotionTrack, InterpolatesLinearlyBetweenSamplesWithoutVelocity) {
    MotionTrack track;
    track.add(sample(1.0, {0, 0, 0}));
    track.add(sample(1.1, {0, 0, -2}));
    const MotionPose p = track.at(1.025, 0.5);
    EXPECT_NEAR(p.position.z, -0.5f, 1e-5f);
    EXPECT_NEAR(p.velocity.z, -20.0f, 1e-3f);
    EXPECT_EQ(p.extrapolated, 0.0);
}

TEST(MotionTrack, HermiteFollowsACircleTheChordsCut) {
    // A car on a 30 m circle at 15 m/s, sampled at 20 Hz with velocities: the curve between two
    // samples stays on the circle far better than the chord.
    const double r = 30.0, w = 0.5; // rad/s
    MotionTrack track;
    auto at = [&](double t) { return glm::vec3(r * std::cos(w * t), 0, r * std::sin(w * t)); };
    auto vel = [&](double t) {
        return glm::vec3(-r * w * std::sin(w * t), 0, r * w * std::cos(w * t));
    };
    for (int i = 0; i <= 20; ++i) {
        double t = i * 0.05;
        track.add(sample(t, at(t), vel(t), true));
    }
    double worstHermite = 0.0, worstChord = 0.0;
    for (int k = 0; k < 100; ++k) {
        double t = 0.0025 + k * 0.0099;
        worstHermite = std::max(worstHermite, double(glm::length(track.at(t, 0).position - at(t))));
        double t0 = std::floor(t / 0.05) * 0.05;
        glm::vec3 chord = glm::mix(at(t0), at(t0 + 0.05), float((t - t0) / 0.05));
        worstChord = std::max(worstChord, double(glm::length(chord - at(t))));
    }
    EXPECT_LT(worstHermite, 1e-4);
    EXPECT_GT(worstChord, 20 * worstHermite);
}

TEST(MotionTrack, SlerpsOrientation) {
    MotionTrack track;
    MotionSample a = sample(0.0, {0, 0, 0}), b = sample(1.0, {0, 0, 0});
    b.orientation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    track.add(a);
    track.add(b);
    const glm::quat q = track.at(0.5, 0.0).orientation;
    EXPECT_NEAR(glm::degrees(glm::angle(q)), 45.0f, 1e-3f);
}

TEST(MotionTrack, ExtrapolatesWithGivenOrDerivedVelocityAndStopsAtTheLimit) {
    MotionTrack derived;
    derived.add(sample(0.0, {0, 0, 0}));
    derived.add(sample(0.1, {1, 0, 0}));
    MotionPose p = derived.at(0.3, 0.5);
    EXPECT_NEAR(p.position.x, 3.0f, 1e-4f);
    EXPECT_NEAR(p.extrapolated, 0.2, 1e-12);
    p = derived.at(5.0, 0.5); // held at 0.5 s past the last sample
    EXPECT_NEAR(p.position.x, 6.0f, 1e-4f);
    EXPECT_NEAR(p.extrapolated, 0.5, 1e-12);

    MotionTrack given;
    given.add(sample(0.0, {0, 0, 0}, {0, 0, -10}, true));
    EXPECT_NEAR(given.at(0.2, 1.0).position.z, -2.0f, 1e-5f);
    EXPECT_EQ(given.at(0.2, 0.0).position.z, 0.0f); // maxExtrapolation 0: hold
}

TEST(MotionTrack, HoldsTheFirstSampleBeforeItAndAtNaN) {
    MotionTrack track;
    track.add(sample(5.0, {1, 2, 3}));
    track.add(sample(6.0, {2, 2, 3}));
    EXPECT_EQ(track.at(0.0, 1.0).position, glm::vec3(1, 2, 3));
    EXPECT_EQ(track.at(NAN, 1.0).position, glm::vec3(1, 2, 3));
}

TEST(MotionTrack, OutOfOrderAndRepeatedSamples) {
    MotionTrack track;
    track.add(sample(0.2, {2, 0, 0}));
    track.add(sample(0.0, {0, 0, 0}));
    track.add(sample(0.1, {5, 0, 0}));
    track.add(sample(0.1, {1, 0, 0})); // the same time again replaces
    track.add(sample(NAN, {9, 9, 9})); // ignored
    EXPECT_EQ(track.size(), 3u);
    EXPECT_NEAR(track.at(0.05, 0).position.x, 0.5f, 1e-5f);
    EXPECT_NEAR(track.at(0.15, 0).position.x, 1.5f, 1e-5f);
}

TEST(MotionTrack, KeepsAtMostTheCapAndForgetsOldSamples) {
    MotionTrack track;
    for (int i = 0; i < 200; ++i) {
        track.add(sample(i * 0.01, {float(i), 0, 0}));
    }
    EXPECT_EQ(track.size(), kMaxMotionSamples);
    track.forgetBefore(1.9);
    EXPECT_LE(track.size(), 12u);
    EXPECT_NEAR(track.at(1.905, 0).position.x, 190.5f, 1e-3f); // still answers after it
}

} // namespace
} // namespace cliphud
