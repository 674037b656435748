#pragma once
// How timed feed updates become the positions the HUD shows: the tracking.* rows of the
// settings table bind to these members, and the defaults here are the settings' defaults (see
// README "Time in the feed" for the measurements behind them). Plain data, no GL.

namespace cliphud {

struct TrackingOptions {
    // Seconds behind the newest sample that objects are shown at, so that the next update has
    // usually arrived and the position is interpolated rather than guessed.
    float delay = 0.1f;
    float maxExtrapolation = 1.0f; // seconds past the last sample that motion is continued
    float staleAfter = 1.0f;       // seconds without an update before a feed object is stale
    float removeAfter = 5.0f;      // seconds without an update before it is removed
};

inline constexpr TrackingOptions kTrackingDefaults{};

} // namespace cliphud
