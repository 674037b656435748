#include "app/viewer/path_session.h"

#include <algorithm>
#include <cmath>

namespace cliphud {

void PathSession::set(CameraPath path, std::string file, Settings& settings) {
    if (mPlayback) {
        mPlayback->restoreSettings(settings);
    }
    mPath = std::move(path);
    mFile = std::move(file);
    mPlayback.reset();
    rebuild(settings);
}

void PathSession::rebuild(Settings& settings) {
    double time = mPlayback ? mPlayback->time() : 0.0;
    bool playing = mPlayback ? mPlayback->playing() : true;
    double speed = mPlayback ? mPlayback->speed() : mPath.speed;
    if (mPath.keys.empty()) {
        if (mPlayback) {
            mPlayback->restoreSettings(settings);
        }
        mPlayback.reset();
        return;
    }
    // The new event player takes its base values at its first update: put them back first.
    if (mPlayback) {
        mPlayback->restoreSettings(settings);
    }
    mPlayback.emplace(mPath);
    mPlayback->setSpeed(speed);
    mPlayback->setPlaying(playing);
    mPlayback->seek(time);
}

std::size_t PathSession::addKey(const Camera& camera, Settings& settings) {
    double t = mPlayback ? mPlayback->time() : 0.0;
    bool taken = std::any_of(mPath.keys.begin(), mPath.keys.end(),
                             [&](const PathKey& k) { return k.t == t; });
    if (taken || (mPlayback && mPlayback->finished())) {
        t = mPath.keys.back().t + 1.0;
    }
    PathKey key = keyFromCamera(camera, t);
    auto at = std::upper_bound(mPath.keys.begin(), mPath.keys.end(), t,
                               [](double v, const PathKey& k) { return v < k.t; });
    std::size_t index = std::size_t(at - mPath.keys.begin());
    mPath.keys.insert(at, key);
    if (mPath.period && mPath.keys.back().t - mPath.keys.front().t > *mPath.period) {
        mPath.period.reset();
    }
    rebuild(settings);
    return index;
}

void PathSession::removeKey(std::size_t index, Settings& settings) {
    if (index >= mPath.keys.size()) {
        return;
    }
    mPath.keys.erase(mPath.keys.begin() + std::ptrdiff_t(index));
    if (mPath.keys.empty() && mPlayback) {
        mPlayback->restoreSettings(settings);
    }
    rebuild(settings);
}

std::size_t PathSession::setKeyTime(std::size_t index, double t, Settings& settings) {
    if (index >= mPath.keys.size() || !std::isfinite(t)) {
        return index;
    }
    PathKey key = mPath.keys[index];
    key.t = t;
    mPath.keys.erase(mPath.keys.begin() + std::ptrdiff_t(index));
    auto at = std::upper_bound(mPath.keys.begin(), mPath.keys.end(), t,
                               [](double v, const PathKey& k) { return v < k.t; });
    std::size_t moved = std::size_t(at - mPath.keys.begin());
    mPath.keys.insert(at, key);
    if (mPath.period && mPath.keys.back().t - mPath.keys.front().t > *mPath.period) {
        mPath.period.reset();
    }
    rebuild(settings);
    return moved;
}

void PathSession::setLoop(bool loop, Settings& settings) {
    mPath.loop = loop;
    if (!loop) {
        mPath.period.reset();
    }
    rebuild(settings);
}

Camera PathSession::update(double seconds, Settings& settings, const Camera& lens) {
    if (!mPlayback) {
        return lens;
    }
    mPlayback->advance(seconds);
    mPlayback->applyEvents(settings);
    return mPlayback->pose().camera(lens);
}

} // namespace cliphud
