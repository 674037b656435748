// ClockOffset: the sender-to-local clock estimate under delay jitter, late bursts, lost
// messages, Unix-time and zero-based senders, and a sender that restarts its clock.

#include "overlay/clock_offset.h"

#include <gtest/gtest.h>

#include <random>

namespace cliphud {
namespace {

TEST(ClockOffset, IsTheLeastDelayedMessageUnderJitter) {
    std::mt19937 rng(7);
    std::exponential_distribution<double> jitter(1.0 / 0.01); // mean 10 ms
    ClockOffset clock;
    const double origin = 1765000000.0; // a sender on Unix time, us on a steady clock at 500 s
    for (int i = 0; i < 200; ++i) {
        double sent = origin + i * 0.05;
        clock.observe(sent, 500.0 + i * 0.05 + 0.002 + jitter(rng));
    }
    EXPECT_NEAR(clock.offset(), 500.0 - origin + 0.002, 0.002);
}

TEST(ClockOffset, LateBurstsAndLostMessagesDoNotMoveIt) {
    ClockOffset clock;
    for (int i = 0; i < 40; ++i) {
        clock.observe(i * 0.05, 100.0 + i * 0.05 + 0.001);
    }
    const double before = clock.offset();
    // A second lost, then ten messages arriving together 0.4 s late.
    for (int i = 60; i < 70; ++i) {
        clock.observe(i * 0.05, 100.0 + 70 * 0.05 + 0.4);
    }
    EXPECT_DOUBLE_EQ(clock.offset(), before);
}

TEST(ClockOffset, AZeroBasedSenderWorksAsWellAsAUnixOne) {
    ClockOffset clock;
    clock.observe(0.0, 12.5);
    EXPECT_TRUE(clock.known());
    EXPECT_DOUBLE_EQ(clock.offset(), 12.5);
}

TEST(ClockOffset, FollowsADriftingClockThroughItsWindow) {
    ClockOffset clock;
    // The sender's clock runs 0.1 % fast: over 60 s the offset moves by 60 ms.
    for (int i = 0; i <= 1200; ++i) {
        double local = i * 0.05;
        clock.observe(local * 1.001, local + 0.001);
    }
    EXPECT_NEAR(clock.offset(), 0.001 - 60.0 * 0.001, 0.011); // within the window's drift
}

TEST(ClockOffset, StartsOverWhenTheSenderRestartsItsClock) {
    ClockOffset clock;
    for (int i = 0; i < 100; ++i) {
        clock.observe(1000.0 + i * 0.05, 10.0 + i * 0.05);
    }
    EXPECT_NEAR(clock.offset(), -990.0, 1e-9);
    // The sender restarts at t = 0; one odd message is not a restart, a run of them is.
    clock.observe(0.0, 15.0);
    EXPECT_NEAR(clock.offset(), -990.0, 1e-9);
    EXPECT_EQ(clock.restarts(), 0u);
    for (std::size_t i = 1; i < kClockJumpMessages; ++i) {
        clock.observe(i * 0.05, 15.0 + i * 0.05);
    }
    EXPECT_EQ(clock.restarts(), 1u);
    EXPECT_NEAR(clock.offset(), 15.0, 1e-9);
}

TEST(ClockOffset, IgnoresNonFiniteTimes) {
    ClockOffset clock;
    clock.observe(NAN, 1.0);
    clock.observe(1.0, INFINITY);
    EXPECT_FALSE(clock.known());
}

} // namespace
} // namespace cliphud

namespace cliphud {
namespace {

TEST(ClockOffsetShown, FollowsSmallStepsGentlyAndJumpsToANewClock) {
    ClockOffset clock;
    EXPECT_EQ(clock.shownOffset(0.0), 0.0); // nothing known yet
    clock.observe(0.0, 10.010);
    EXPECT_DOUBLE_EQ(clock.shownOffset(10.0), 10.010); // the first estimate at once
    clock.observe(0.05, 10.052); // a less-delayed message: the estimate drops 8 ms
    EXPECT_NEAR(clock.offset(), 10.002, 1e-12);
    const double later = clock.shownOffset(10.1); // 0.1 s later: at most 1 ms taken up
    EXPECT_NEAR(later, 10.009, 1e-9);
    EXPECT_NEAR(clock.shownOffset(11.0), 10.002, 1e-9);    // caught up within a second
    for (std::size_t i = 0; i < kClockJumpMessages; ++i) { // a new sender clock
        clock.observe(double(i), 500.0 + double(i));
    }
    EXPECT_NEAR(clock.shownOffset(510.0), 500.0, 1e-9);
}

} // namespace
} // namespace cliphud
