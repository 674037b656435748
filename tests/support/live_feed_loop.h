#pragma once
// The frame side of a live feed, step for step as TrackingSources::update runs it for
// `--feed udp:` (take the queue, the sender's clock offset, the registry's apply, the frame's
// sampling at now - offset - delay), over a queue the caller fills, with counts of what was
// taken and applied: for the apply step's benchmark, which must feed the queue itself.
// Header-only, like udp_sender.h. Keep it in step with tracking_sources.cpp.

#include "app/tracking/tracked_objects.h"
#include "app/tracking/update_queue.h"
#include "overlay/clock_offset.h"
#include "render/scene/scene.h"

#include <vector>

namespace cliphud::test {

class LiveFeedLoop {
public:
    explicit LiveFeedLoop(const Scene& scene) { mRegistry.reset(scene, {}); }

    UpdateQueue& queue() { return mQueue; }

    const std::vector<TrackedObject>& update(const Scene& scene, double now,
                                             const TrackingOptions& options) {
        if (mQueue.tryTakeAll(mTaken)) {
            for (const FeedItem& item : mTaken) {
                if (item.update.time) {
                    mOffset.observe(*item.update.time, item.arrival);
                    if (mOffset.restarts() != mRestarts) {
                        mRestarts = mOffset.restarts();
                        mRegistry.clearMotion();
                    }
                }
                ++mTakenCount;
                if (mRegistry.apply(scene, item.update, item.arrival).empty()) {
                    ++mApplied;
                }
            }
            mDropped += mQueue.takeDropped();
        }
        TrackingFrame frame;
        frame.now = now;
        frame.senderTime = now - mOffset.shownOffset(now) - double(options.delay);
        frame.options = options;
        return mRegistry.frame(scene, frame);
    }

    std::size_t taken() const { return mTakenCount; }
    std::size_t applied() const { return mApplied; }
    std::size_t dropped() const { return mDropped; }
    const TrackedObjects& registry() const { return mRegistry; }

private:
    TrackedObjects mRegistry;
    UpdateQueue mQueue;
    std::vector<FeedItem> mTaken;
    ClockOffset mOffset;
    std::size_t mRestarts = 0;
    std::size_t mTakenCount = 0, mApplied = 0, mDropped = 0;
};

} // namespace cliphud::test
