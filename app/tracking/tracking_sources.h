#pragma once
// The three sources of tracked objects behind one object, for `cliphud view` and `render`:
// the scene's node extras, an optional tracks file (--tracks) and an optional feed (--feed,
// feed_spec.h: live, or a file replayed), whose messages may be recorded (--record-feed).
// The frame loop calls update() once per frame after animating the scene; it never waits on a
// live feed.
//
// The feed clock: a live feed's arrivals and a replay's recorded arrivals are compared with
// the feed clock's now, which is the steady clock, except for a replay under FeedClock::Scene
// (`cliphud render`), where it is the scene clock, so a replayed feed renders the same twice.
//
//   TrackingSources tracking(scene, commandLine);    // before opening a window
//   ... each frame, after animateScene():
//   const std::vector<TrackedObject>& objects = tracking.update(scene);
//
// A problem with a feed update that only the registry can see (an unknown node name, a new id
// without a position) is logged like a malformed line, rate-limited, and the update skipped.

#include "app/cli/command_line.h"
#include "app/tracking/feed_reader.h"
#include "app/tracking/feed_recorder.h"
#include "app/tracking/feed_replay.h"
#include "app/tracking/tracked_objects.h"
#include "app/tracking/tracks_file.h"
#include "app/tracking/update_queue.h"
#include "overlay/clock_offset.h"
#include "overlay/tracking_options.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cliphud {

enum class FeedClock { Steady, Scene };

// `options` with --tracks, --feed and --record-feed appended, for the option list of a command
// that builds its TrackingSources from its command line.
std::vector<OptionSpec> withTrackingOptions(std::vector<OptionSpec> options);

class TrackingSources {
public:
    // Throws BadInputError (the tracks file: bad field, unknown node; a feed file that cannot
    // be read; a record file that cannot be written) or std::runtime_error (the UDP port
    // cannot be bound).
    TrackingSources(const Scene& scene, const std::optional<std::string>& tracksPath,
                    const std::optional<FeedSpec>& feed, FeedClock clock = FeedClock::Steady,
                    const std::optional<std::string>& recordPath = std::nullopt);
    // The same from the values of --tracks, --feed and --record-feed (options "tracks", "feed"
    // and "record-feed" of `commandLine`); a bad --feed value throws UsageError, before any
    // file is read.
    TrackingSources(const Scene& scene, const CommandLine& commandLine,
                    FeedClock clock = FeedClock::Steady);
    ~TrackingSources();

    // Another scene was loaded (the viewer's drag and drop): rebuilds the scene's and the
    // file's objects for it; objects the feed created are dropped (the feed re-creates them).
    // Returns the file entries that no longer apply, as one line ("" when all do); also logged.
    std::string sceneChanged(const Scene& scene);

    // Applies the feed's pending updates (a replay's up to the feed clock's now), samples the
    // timed objects at now - options.delay, then moves node-following objects. Never blocks.
    // `sceneSeconds` is the scene clock (the feed clock under FeedClock::Scene).
    const std::vector<TrackedObject>& update(const Scene& scene, double sceneSeconds = 0.0,
                                             const TrackingOptions& options = kTrackingDefaults);
    // The feed clock's now at the last update(), and the sender time timed objects were
    // shown at then (now - the shown clock offset - tracking.delay).
    double feedNow() const { return mNow; }
    double senderTimeShown() const { return mSenderTime; }
    // The arrivals (steady seconds) of the live updates the last update() applied: the
    // viewer measures their latency to the presented frame (feed_latency.h).
    const std::vector<double>& appliedArrivals() const { return mAppliedArrivals; }
    const std::vector<TrackedObject>& objects() const { return mRegistry.objects(); }
    const TrackedObjects& registry() const { return mRegistry; }
    // Null without a live --feed.
    const FeedReader* feed() const { return mFeed.get(); }
    // Null without --feed file:PATH.
    const FeedReplay* replay() const { return mReplay.get(); }
    // The sender's clock offset estimate (ours minus the sender's), from timed updates.
    const ClockOffset& clockOffset() const { return mOffset; }

private:
    std::vector<TrackFileEntry> mFileEntries;
    TrackedObjects mRegistry;
    UpdateQueue mQueue;
    std::vector<FeedItem> mTaken;
    RateLimit mLimit{5, 1.0};
    void applyTaken(const Scene& scene);

    FeedClock mClock;
    double mNow = 0.0;
    double mSenderTime = 0.0;
    std::optional<double> mReplayStart; // steady seconds at the first update() of a replay
    ClockOffset mOffset;
    std::vector<double> mAppliedArrivals;
    std::size_t mOffsetRestarts = 0;
    std::unique_ptr<FeedReplay> mReplay;
    std::unique_ptr<FeedRecorder> mRecorder;
    std::unique_ptr<FeedReader> mFeed; // last: its thread stops before the queue goes
};

} // namespace cliphud
