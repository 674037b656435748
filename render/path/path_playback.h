#pragma once
// A camera path being played: the playback clock (play, pause, seek, speed), the pose at the
// current time and the path's events applied to the settings. The viewer advances it by wall
// time; `cliphud render` seeks it to frame / fps, so both see the same poses and settings.

#include "render/path/camera_path.h"
#include "render/path/path_events.h"

namespace cliphud {

class PathPlayback {
public:
    explicit PathPlayback(CameraPath path); // throws std::invalid_argument (see PathEvaluator)

    const CameraPath& path() const { return mPath; }
    const PathEvaluator& evaluator() const { return mEvaluator; }

    // Playing: moves the clock by seconds x speed.
    void advance(double seconds);
    // Path time t (wrapped on loops, clamped on open paths).
    void seek(double t);
    double time() const { return mEvaluator.wrap(mClock); }
    bool playing() const { return mPlaying; }
    void setPlaying(bool playing) { mPlaying = playing; }
    double speed() const { return mSpeed; }
    void setSpeed(double speed) { mSpeed = speed; }
    // The frames a render of the whole path takes at `fps` frames per second of scene time: an
    // open path ends on its last key; a loop's last frame would repeat its first, so it has none.
    int frameCount(int fps) const;
    // An open path that reached its last key.
    bool finished() const { return !mEvaluator.loop() && mClock >= mEvaluator.end(); }

    CameraPose pose() const { return mEvaluator.at(time()); }
    void applyEvents(Settings& settings) { mEvents.update(time(), settings); }
    // Undoes the events (call before dropping the playback).
    void restoreSettings(Settings& settings) { mEvents.restore(settings); }

private:
    CameraPath mPath;
    PathEvaluator mEvaluator;
    PathEventPlayer mEvents;
    double mClock = 0.0; // unwrapped path time
    double mSpeed = 1.0;
    bool mPlaying = true;
};

} // namespace cliphud
