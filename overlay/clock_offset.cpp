#include "overlay/clock_offset.h"

#include <algorithm>
#include <cmath>

namespace cliphud {

void ClockOffset::reset() {
    mWindow.clear();
    mJumps = 0;
    mShowing = false;
}

double ClockOffset::shownOffset(double now) {
    if (!known()) {
        return 0.0;
    }
    const double target = offset();
    if (!mShowing || !(std::fabs(target - mShown) <= kOffsetJump)) {
        mShown = target;
    } else {
        const double step = kOffsetSlew * std::max(0.0, now - mShownAt);
        mShown += std::clamp(target - mShown, -step, step);
    }
    mShownAt = now;
    mShowing = true;
    return mShown;
}

void ClockOffset::observe(double sent, double arrival) {
    const double d = arrival - sent;
    if (!std::isfinite(d)) {
        return;
    }
    if (!mWindow.empty() && std::fabs(d - offset()) >= kClockJump) {
        if (++mJumps < kClockJumpMessages) {
            return;
        }
        reset();
        ++mRestarts;
    } else {
        mJumps = 0;
    }
    // Sliding-window minimum: an entry with a larger difference than a newer one can never be
    // the minimum again.
    while (!mWindow.empty() && mWindow.back().difference >= d) {
        mWindow.pop_back();
    }
    mWindow.push_back({arrival, d});
    while (mWindow.front().arrival < arrival - kClockWindow) {
        mWindow.pop_front();
    }
}

} // namespace cliphud
