#pragma once
// Lets a burst of messages through per time window and counts the rest, so a flood of bad
// feed lines costs a few log lines per second instead of one per line. The clock is passed in
// (seconds, any origin, never decreasing) so the behaviour is testable without sleeping.

#include <cstddef>

namespace cliphud {

class RateLimit {
public:
    RateLimit(std::size_t burst, double windowSeconds) : mBurst(burst), mWindow(windowSeconds) {}

    // True when a message at `now` may be shown; refused ones are counted for takeSuppressed().
    bool admit(double now);
    // Messages refused in windows that have ended by `now` and not yet reported; resets the
    // count. Call it also when idle, so the end of a flood is reported.
    std::size_t takeSuppressed(double now);

private:
    void roll(double now);

    std::size_t mBurst;
    double mWindow;
    double mWindowStart = -1e300;
    std::size_t mShown = 0;
    std::size_t mRefusedThisWindow = 0;
    std::size_t mRefusedEarlier = 0;
};

} // namespace cliphud
