// The reader-to-frame hand-over under a real writer thread, its bound, and the log limiter.

#include "app/tracking/rate_limit.h"
#include "app/tracking/update_queue.h"

#include <gtest/gtest.h>

#include <thread>

namespace cliphud {
namespace {

FeedItem item(int n) {
    FeedItem it;
    it.update.id = std::to_string(n);
    it.origin = "test line " + std::to_string(n);
    return it;
}

TEST(UpdateQueue, EveryItemArrivesOnceAndInOrderUnderAWriterThread) {
    constexpr int kItems = 50000;
    UpdateQueue queue;
    std::thread writer([&] {
        for (int i = 0; i < kItems; ++i) {
            ASSERT_TRUE(queue.push(item(i)));
        }
    });
    std::vector<FeedItem> taken;
    int next = 0;
    std::size_t busy = 0;
    while (next < kItems) {
        if (!queue.tryTakeAll(taken)) {
            ++busy; // the writer held the lock: this "frame" took nothing and did not wait
            EXPECT_TRUE(taken.empty());
            continue;
        }
        for (const FeedItem& it : taken) {
            ASSERT_EQ(it.update.id, std::to_string(next)) << "lost, repeated or reordered";
            ++next;
        }
        std::this_thread::yield();
    }
    writer.join();
    EXPECT_TRUE(queue.tryTakeAll(taken));
    EXPECT_TRUE(taken.empty());
    EXPECT_EQ(queue.takeDropped(), 0u);
    std::printf("frames that found the lock busy: %zu\n", busy);
}

TEST(UpdateQueue, FullQueueDropsAndCounts) {
    UpdateQueue queue(3);
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(queue.push(item(i)), i < 3);
    }
    EXPECT_EQ(queue.takeDropped(), 2u);
    EXPECT_EQ(queue.takeDropped(), 0u);
    std::vector<FeedItem> taken;
    ASSERT_TRUE(queue.tryTakeAll(taken));
    ASSERT_EQ(taken.size(), 3u);
    EXPECT_EQ(taken[2].update.id, "2");
    EXPECT_TRUE(queue.push(item(9))); // room again after the frame took them
}

TEST(RateLimit, BurstPerWindowThenCountsTheRest) {
    RateLimit limit(3, 1.0);
    int shown = 0;
    for (int i = 0; i < 100; ++i) {
        shown += limit.admit(10.0 + i * 0.001) ? 1 : 0; // 100 lines within 0.1 s
    }
    EXPECT_EQ(shown, 3);
    EXPECT_EQ(limit.takeSuppressed(10.5), 0u); // the window has not ended
    EXPECT_EQ(limit.takeSuppressed(11.2), 97u);
    EXPECT_EQ(limit.takeSuppressed(20.0), 0u);
    EXPECT_TRUE(limit.admit(20.0)); // a new window admits again
}

} // namespace
} // namespace cliphud
