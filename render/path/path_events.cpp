#include "render/path/path_events.h"

#include <algorithm>

namespace cliphud {

PathEventPlayer::PathEventPlayer(std::vector<PathEvent> events) : mEvents(std::move(events)) {
    std::stable_sort(mEvents.begin(), mEvents.end(),
                     [](const PathEvent& a, const PathEvent& b) { return a.t < b.t; });
}

void PathEventPlayer::update(double t, Settings& settings) {
    if (!mHaveBase) {
        for (const PathEvent& e : mEvents) {
            for (const auto& entry : e.set) {
                // A named reference, not a structured binding: clang before 16 (the fuzz
                // build) cannot capture those in a lambda.
                const std::string& key = entry.first;
                bool known = std::any_of(mBase.begin(), mBase.end(),
                                         [&](const auto& b) { return b.first == key; });
                if (!known) {
                    mBase.emplace_back(key, settings.text(key));
                }
            }
        }
        mHaveBase = true;
    }
    std::size_t wanted =
        std::size_t(std::upper_bound(mEvents.begin(), mEvents.end(), t,
                                     [](double value, const PathEvent& e) { return value < e.t; }) -
                    mEvents.begin());
    if (wanted == mPassed) {
        return;
    }
    std::size_t from = mPassed;
    if (wanted < mPassed) {
        restore(settings);
        from = 0;
    }
    for (std::size_t i = from; i < wanted; ++i) {
        for (const auto& [key, value] : mEvents[i].set) {
            settings.assign(key + "=" + value);
        }
    }
    mPassed = wanted;
}

void PathEventPlayer::restore(Settings& settings) {
    for (const auto& [key, value] : mBase) {
        settings.set(key, value);
    }
    mPassed = 0;
}

void checkEventAssignment(const std::string& key, const std::string& value) {
    Settings scratch;
    scratch.assign(key + "=" + value);
}

} // namespace cliphud
