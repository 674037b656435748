#pragma once
// Plays a camera path's timed events on a Settings table. The settings at path time t are a
// function of t alone: the values the touched keys had when playback started, then every event
// with time <= t in order. So scrubbing backwards, or a looping path coming round, undoes the
// events that lie ahead, and two runs over the same times see the same settings.
//
// Settings are written only when the set of passed events changes, so a setting the user
// changes by hand during playback stays until the next event (or a rewind) touches its key.

#include "render/path/camera_path.h"
#include "render/settings.h"

#include <string>
#include <utility>
#include <vector>

namespace cliphud {

class PathEventPlayer {
public:
    PathEventPlayer() = default;
    explicit PathEventPlayer(std::vector<PathEvent> events); // sorted by time

    // Brings `settings` to path time t (already wrapped). Throws SettingError for a bad event;
    // path files are checked when loaded, so that only happens for paths built in code.
    void update(double t, Settings& settings);
    // Puts back the values the touched keys had before the first update.
    void restore(Settings& settings);

    const std::vector<PathEvent>& events() const { return mEvents; }
    std::size_t passed() const { return mPassed; } // events applied by the last update

private:
    std::vector<PathEvent> mEvents;
    std::vector<std::pair<std::string, std::string>> mBase; // key, value before playback
    bool mHaveBase = false;
    std::size_t mPassed = 0;
};

// Checks one event assignment against the settings table without changing anything; throws
// SettingError naming the key and what it accepts.
void checkEventAssignment(const std::string& key, const std::string& value);

} // namespace cliphud
