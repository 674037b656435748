#include "app/tracking/tracking_sources.h"

#include "app/exit_codes.h"
#include "render/log.h"

#include <chrono>

namespace cliphud {
namespace {

std::optional<std::string> optionalValue(const CommandLine& cl, const std::string& name) {
    return cl.has(name) ? std::optional<std::string>(cl.value(name)) : std::nullopt;
}

} // namespace

std::vector<OptionSpec> withTrackingOptions(std::vector<OptionSpec> options) {
    options.push_back(
        {"tracks", "FILE.json", "tracked objects to add to the scene's (README: Tracked objects)"});
    options.push_back({"feed", "SOURCE",
                       "tracked-object updates: stdin, udp:[ADDR:]PORT, osi+udp:[ADDR:]PORT, "
                       "file:PATH (JSON lines or .osi trace, replayed) or ws://HOST:PORT[/TOPIC] "
                       "(Foxglove)"});
    options.push_back({"record-feed", "FILE",
                       "write every feed message with its arrival time (JSON lines that --feed "
                       "file:FILE replays)"});
    return options;
}

TrackingSources::TrackingSources(const Scene& scene, const std::optional<std::string>& tracksPath,
                                 const std::optional<FeedSpec>& feed, FeedClock clock,
                                 const std::optional<std::string>& recordPath)
    : mClock(clock) {
    if (tracksPath) {
        mFileEntries = loadTracksFile(*tracksPath);
    }
    std::vector<std::string> errors = mRegistry.reset(scene, mFileEntries);
    if (!errors.empty()) {
        throw BadInputError(errors.front());
    }
    if (feed && feed->source == FeedSpec::Source::File) {
        if (recordPath) {
            throw UsageError("--record-feed: records a live feed; --feed " + feed->name() +
                             " is a file already");
        }
        mReplay = std::make_unique<FeedReplay>(*feed);
        return;
    }
    if (recordPath) {
        mRecorder = std::make_unique<FeedRecorder>(*recordPath);
    }
    if (feed) {
        mFeed = std::make_unique<FeedReader>(*feed, mQueue, mRecorder.get());
        logInfo("feed " + mFeed->name() + ": listening");
    }
}

TrackingSources::TrackingSources(const Scene& scene, const CommandLine& commandLine,
                                 FeedClock clock)
    : TrackingSources(scene, optionalValue(commandLine, "tracks"),
                      commandLine.has("feed")
                          ? std::optional<FeedSpec>(parseFeedSpec(commandLine.value("feed")))
                          : std::nullopt,
                      clock, optionalValue(commandLine, "record-feed")) {}

TrackingSources::~TrackingSources() = default;

std::string TrackingSources::sceneChanged(const Scene& scene) {
    std::vector<std::string> errors = mRegistry.reset(scene, mFileEntries);
    std::string joined;
    for (const std::string& e : errors) {
        logWarning(e + " (skipped for this scene)");
        joined += (joined.empty() ? "" : "; ") + e;
    }
    return joined;
}

void TrackingSources::applyTaken(const Scene& scene) {
    for (const FeedItem& item : mTaken) {
        if (mFeed) {
            mAppliedArrivals.push_back(item.arrival);
        }
        if (item.update.time) {
            mOffset.observe(*item.update.time, item.arrival);
            if (mOffset.restarts() != mOffsetRestarts) {
                mOffsetRestarts = mOffset.restarts();
                mRegistry.clearMotion();
                logInfo("feed: the sender's clock restarted; following the new one");
            }
        }
        std::string error = mRegistry.apply(scene, item.update, item.arrival);
        if (!error.empty() && mLimit.admit(FeedReader::now())) {
            logWarning(item.origin + ": " + error + " (skipped)");
        }
    }
    if (std::size_t n = mLimit.takeSuppressed(FeedReader::now())) {
        logWarning("feed: " + std::to_string(n) + " more updates skipped without a message");
    }
}

const std::vector<TrackedObject>& TrackingSources::update(const Scene& scene, double sceneSeconds,
                                                          const TrackingOptions& options) {
    mAppliedArrivals.clear();
    if (mReplay) {
        if (mClock == FeedClock::Scene) {
            mNow = sceneSeconds;
        } else {
            if (!mReplayStart) {
                mReplayStart = FeedReader::now();
            }
            mNow = FeedReader::now() - *mReplayStart;
        }
        mTaken.clear();
        mReplay->release(mNow, mTaken);
        applyTaken(scene);
    } else if (mFeed) {
        mNow = FeedReader::now();
        if (mQueue.tryTakeAll(mTaken)) {
            applyTaken(scene);
            if (std::size_t dropped = mQueue.takeDropped()) {
                logWarning("feed " + mFeed->name() + ": " + std::to_string(dropped) +
                           " updates dropped, the frame loop fell behind");
            }
        }
    } else {
        mNow = sceneSeconds;
    }
    TrackingFrame frame;
    frame.now = mNow;
    frame.senderTime = mNow - mOffset.shownOffset(mNow) - double(options.delay);
    mSenderTime = frame.senderTime;
    frame.options = options;
    return mRegistry.frame(scene, frame);
}

} // namespace cliphud
