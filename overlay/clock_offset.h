#pragma once
// The offset between a sender's clock and ours, from the messages' own times and their
// arrival: offset = arrival - sent, so a sender time s is our time s + offset. Network and
// scheduling delays only ever make a message later, so the estimate is the smallest
// arrival - sent seen over the last kClockWindow seconds (the least-delayed message), which
// late bursts and lost messages do not move, and which follows a slowly drifting clock.
// A sender that restarts its clock (t back to 0, or to Unix time) shows as a run of
// differences kClockJump or more away from the estimate: after kClockJumpMessages of them in a
// row the estimate starts over from them. Works for any origin of the sender's clock.

#include <cstddef>
#include <deque>

namespace cliphud {

inline constexpr double kClockWindow = 10.0; // seconds of arrivals the minimum is over
inline constexpr double kClockJump = 3.0;    // seconds: a difference this far is a new clock
inline constexpr std::size_t kClockJumpMessages = 10;
inline constexpr double kOffsetSlew = 0.01; // 1 %: a 10 ms step is taken up over a second
inline constexpr double kOffsetJump = 0.25; // seconds

class ClockOffset {
public:
    // One message sent at `sent` (sender's clock) arrived at `arrival` (ours).
    void observe(double sent, double arrival);
    bool known() const { return !mWindow.empty(); }
    // Our time minus the sender's; 0 until known().
    double offset() const { return mWindow.empty() ? 0.0 : mWindow.front().difference; }
    void reset();
    // The offset to show objects with at `now` (our clock). The estimate steps by a few
    // milliseconds whenever a less-delayed message comes; shown directly, each step would jolt
    // every marker by speed x step. This follows it at kOffsetSlew seconds per second instead,
    // and jumps only for a difference over kOffsetJump (a new sender clock) or at the start.
    double shownOffset(double now);
    // How many times the estimate started over (a new sender clock): samples taken before on
    // the old clock no longer compare with new ones.
    std::size_t restarts() const { return mRestarts; }

private:
    struct Entry {
        double arrival;
        double difference;
    };
    std::deque<Entry> mWindow; // monotone: differences increase from the front
    std::size_t mJumps = 0;
    std::size_t mRestarts = 0;
    double mShown = 0.0;
    double mShownAt = 0.0;
    bool mShowing = false;
};

} // namespace cliphud
