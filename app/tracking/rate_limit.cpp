#include "app/tracking/rate_limit.h"

namespace cliphud {

void RateLimit::roll(double now) {
    if (now >= mWindowStart + mWindow) {
        mWindowStart = now;
        mShown = 0;
        mRefusedEarlier += mRefusedThisWindow;
        mRefusedThisWindow = 0;
    }
}

bool RateLimit::admit(double now) {
    roll(now);
    if (mShown < mBurst) {
        ++mShown;
        return true;
    }
    ++mRefusedThisWindow;
    return false;
}

std::size_t RateLimit::takeSuppressed(double now) {
    roll(now);
    std::size_t n = mRefusedEarlier;
    mRefusedEarlier = 0;
    return n;
}

} // namespace cliphud
