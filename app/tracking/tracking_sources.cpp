#include "app/tracking/tracking_sources.h"

#include "app/exit_codes.h"
#include "render/log.h"

#include <chrono>

namespace cliphud {
namespace {

std::optional<std::string> optionalValue(const CommandLine& cl, const std::string& name) {
    return cl.has(name) ? std::optional<std::string>(cl.value(name)) : std::nullopt;
}

double secondsNow() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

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

const std::vector<TrackedObject>& TrackingSources::update(const Scene& scene, double,
                                                          const TrackingOptions&) {
    mNow = FeedReader::now();
    if (mFeed && mQueue.tryTakeAll(mTaken)) {
        for (const FeedItem& item : mTaken) {
            std::string error = mRegistry.apply(scene, item.update);
            if (!error.empty() && mLimit.admit(secondsNow())) {
                logWarning(item.origin + ": " + error + " (skipped)");
            }
        }
        if (std::size_t dropped = mQueue.takeDropped()) {
            logWarning("feed " + mFeed->name() + ": " + std::to_string(dropped) +
                       " updates dropped, the frame loop fell behind");
        }
        if (std::size_t n = mLimit.takeSuppressed(secondsNow())) {
            logWarning("feed " + mFeed->name() + ": " + std::to_string(n) +
                       " more updates skipped without a message");
        }
    }
    return mRegistry.frame(scene);
}

} // namespace cliphud
