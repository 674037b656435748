#pragma once
// The hand-over from the feed's reader thread to the frame loop. The reader pushes parsed
// updates; the frame loop takes all of them at once and never waits: when the reader holds
// the lock at that instant, the frame takes nothing and the updates wait for the next frame.
// Bounded, so a frame loop that stops draining cannot make a fast feed eat all memory: past
// the capacity, updates are dropped and counted.

#include "app/tracking/track_update.h"

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

namespace cliphud {

struct FeedItem {
    TrackUpdate update;
    std::string origin; // "feed udp:9000 line 12", for messages about this update
    double arrival = 0; // seconds on the feed's clock (FeedReader::now() for live feeds)
};

class UpdateQueue {
public:
    explicit UpdateQueue(std::size_t capacity = 1 << 20) : mCapacity(capacity) {}

    // Reader side. False when the queue is full and the item was dropped.
    bool push(FeedItem item);
    // Frame side: replaces `out` with everything pushed since the last successful take, in
    // push order. Never blocks; false (and `out` empty) when the lock was busy.
    bool tryTakeAll(std::vector<FeedItem>& out);
    // Items dropped because the queue was full, since the last call.
    std::size_t takeDropped() { return mDropped.exchange(0); }

private:
    std::size_t mCapacity;
    std::mutex mMutex;
    std::vector<FeedItem> mPending;
    std::atomic<std::size_t> mDropped{0};
};

} // namespace cliphud
