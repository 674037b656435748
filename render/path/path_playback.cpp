#include "render/path/path_playback.h"

#include <algorithm>
#include <cmath>

namespace cliphud {

PathPlayback::PathPlayback(CameraPath path)
    : mPath(std::move(path)), mEvaluator(mPath), mEvents(mPath.events), mClock(mEvaluator.start()),
      mSpeed(mPath.speed) {}

void PathPlayback::advance(double seconds) {
    if (!mPlaying || !std::isfinite(seconds)) {
        return;
    }
    mClock += seconds * mSpeed;
    // Keep the clock near the path so that a long session does not lose precision.
    mClock = mEvaluator.wrap(mClock);
}

void PathPlayback::seek(double t) {
    mClock = mEvaluator.wrap(t);
}

int PathPlayback::frameCount(int fps) const {
    const double seconds = (mEvaluator.end() - mEvaluator.start()) / mSpeed;
    return std::max(1, int(std::floor(seconds * fps + 1e-9)) + (mEvaluator.loop() ? 0 : 1));
}

} // namespace cliphud
