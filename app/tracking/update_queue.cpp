#include "app/tracking/update_queue.h"

namespace cliphud {

bool UpdateQueue::push(FeedItem item) {
    std::lock_guard<std::mutex> lock(mMutex);
    if (mPending.size() >= mCapacity) {
        mDropped.fetch_add(1);
        return false;
    }
    mPending.push_back(std::move(item));
    return true;
}

bool UpdateQueue::tryTakeAll(std::vector<FeedItem>& out) {
    out.clear();
    std::unique_lock<std::mutex> lock(mMutex, std::try_to_lock);
    if (!lock.owns_lock()) {
        return false;
    }
    // A swap under the lock: the reader's next push reuses the frame's old buffer.
    out.swap(mPending);
    return true;
}

} // namespace cliphud
