// The Foxglove WebSocket client against a real server (scripts/node/foxglove_scene_server.mjs,
// npm @foxglove/ws-protocol), through the feed reader: the scripted car arrives where the
// script put it, in scene axes, at the script's speed by its own timestamps; the deletion
// removes it; a channel advertised again is subscribed again; decoy channels (another topic,
// protobuf) are not read; a server that comes late, or goes and comes back, is reconnected to
// with one warning per outage; the destructor is prompt in every state.

#include "app/tracking/feed_reader.h"
#include "app/tracking/feed_spec.h"
#include "render/log.h"
#include "tests/support/foxglove_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace cliphud::test {
namespace {

// Warnings from any thread (the client logs from its own).
class Warnings {
public:
    Warnings() {
        setLogSink([this](LogLevel level, std::string_view m) {
            if (level == LogLevel::Warning) {
                std::lock_guard<std::mutex> lock(mMutex);
                mLines.emplace_back(m);
            }
        });
    }
    ~Warnings() { setLogSink({}); }
    std::vector<std::string> lines() {
        std::lock_guard<std::mutex> lock(mMutex);
        return mLines;
    }
    std::size_t count(const std::string& part) {
        std::size_t n = 0;
        for (const std::string& l : lines()) {
            n += l.find(part) != std::string::npos;
        }
        return n;
    }

private:
    std::mutex mMutex;
    std::vector<std::string> mLines;
};

// Takes updates until `done` says so or `seconds` pass; true when `done` did.
bool collect(UpdateQueue& queue, std::vector<FeedItem>& all, double seconds,
             const std::function<bool(const std::vector<FeedItem>&)>& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::vector<FeedItem> taken;
    while (std::chrono::steady_clock::now() < deadline) {
        if (queue.tryTakeAll(taken)) {
            all.insert(all.end(), taken.begin(), taken.end());
        }
        if (done(all)) {
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

std::size_t countOf(const std::vector<FeedItem>& items, const std::string& id, bool removed) {
    std::size_t n = 0;
    for (const FeedItem& i : items) {
        n += i.update.id == id && i.update.remove == removed;
    }
    return n;
}

TEST(FoxgloveClient, ScriptedServerDrivesUpdatesThroughTheFeedReader) {
    FoxgloveServer server(CLIPHUD_SOURCE_DIR, {"--decoys", "--readvertise", "--hold", "0.3",
                                               "--drive", "0.8", "--gone", "0.4"});
    ASSERT_NE(server.port(), 0) << server.error();
    UpdateQueue queue;
    FeedReader reader(parseFeedSpec("ws://127.0.0.1:" + std::to_string(server.port()) + "/scene"),
                      queue);
    std::vector<FeedItem> all;
    // Two deletions and the car seen after them: two whole cycles, the second on the channel
    // advertised again under a new id.
    const bool done = collect(queue, all, 20.0, [](const std::vector<FeedItem>& items) {
        std::size_t removes = 0;
        bool carAfter = false;
        for (const FeedItem& i : items) {
            if (i.update.id == "fox:car") {
                removes += i.update.remove;
                carAfter = removes >= 2 && !i.update.remove;
            }
        }
        return carAfter;
    });
    ASSERT_TRUE(done) << all.size() << " updates, " << countOf(all, "fox:car", true)
                      << " deletions of the car";
    EXPECT_EQ(countOf(all, "fox:decoy", false), 0u) << "the /other topic was read";
    EXPECT_GT(countOf(all, "fox:sign", false), 10u);

    // Holding: at Foxglove (30, -2, 0.75), which is the scene's (2, 0.75, -30).
    bool held = false;
    // Driving: along scene -Z at 20 m/s by the entities' own timestamps.
    std::vector<std::pair<double, float>> drive; // (time, z) of the first cycle
    for (const FeedItem& i : all) {
        const TrackUpdate& u = i.update;
        if (u.id == "fox:car" && u.remove) {
            break;
        }
        if (u.id != "fox:car") {
            continue;
        }
        ASSERT_TRUE(u.position && u.halfExtent && u.time && u.orientation);
        EXPECT_NEAR(u.position->x, 2.0f, 1e-4f);
        EXPECT_NEAR(u.position->y, 0.75f, 1e-4f);
        EXPECT_NEAR(u.halfExtent->z, 2.25f, 1e-5f);
        EXPECT_EQ(u.label.value_or(""), "Car 1 (cycle 0)");
        EXPECT_EQ(u.kind.value_or(""), "vehicle");
        held = held || std::fabs(u.position->z + 30.0f) < 1e-4f;
        if (u.position->z < -30.01f) {
            drive.emplace_back(*u.time, u.position->z);
        }
    }
    EXPECT_TRUE(held);
    ASSERT_GE(drive.size(), 5u);
    for (std::size_t k = 1; k < drive.size(); ++k) {
        const double dt = drive[k].first - drive[k - 1].first;
        ASSERT_GT(dt, 0.0) << "timestamps must increase";
        EXPECT_NEAR((drive[k].second - drive[k - 1].second) / dt, -20.0, 0.5) << "at " << k;
    }
    // The sign's 2 s lifetime comes through for the registry to apply.
    for (const FeedItem& i : all) {
        if (i.update.id == "fox:sign") {
            EXPECT_NEAR(i.update.lifetime.value_or(0.0), 2.0, 1e-9);
        }
    }
}

TEST(FoxgloveClient, ReconnectsEverySecondWithOneWarningPerOutage) {
    Warnings warnings;
    const int port = freeTcpPort();
    ASSERT_NE(port, 0);
    const std::string args = std::to_string(port);
    UpdateQueue queue;
    FeedReader reader(parseFeedSpec("ws://127.0.0.1:" + args + "/scene"), queue);
    std::this_thread::sleep_for(std::chrono::milliseconds(2500)); // about three attempts
    EXPECT_EQ(warnings.count("trying again every second"), 1u);
    EXPECT_EQ(warnings.count("cannot connect to ws://127.0.0.1:" + args), 1u);

    std::vector<FeedItem> all;
    auto gotCar = [&](const std::vector<FeedItem>& items) {
        return countOf(items, "fox:car", false) > 0;
    };
    {
        FoxgloveServer server(CLIPHUD_SOURCE_DIR, {"--port", args});
        ASSERT_EQ(server.port(), port) << server.error();
        EXPECT_TRUE(collect(queue, all, 10.0, gotCar)) << "not connected after the server came";
    }
    // The server went away: one more warning, then it comes back and is read again.
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    EXPECT_EQ(warnings.count("trying again every second"), 2u);
    EXPECT_EQ(warnings.count("connection closed"), 1u);
    all.clear();
    FoxgloveServer again(CLIPHUD_SOURCE_DIR, {"--port", args});
    ASSERT_EQ(again.port(), port) << again.error();
    EXPECT_TRUE(collect(queue, all, 10.0, gotCar)) << "not reconnected";
    EXPECT_EQ(warnings.count("trying again every second"), 2u);
}

TEST(FoxgloveClient, DestructorIsPromptWhileRetryingConnectingOrConnected) {
    auto timeToDestroy = [](const std::string& feed, double wait) {
        UpdateQueue queue;
        auto reader = std::make_unique<FeedReader>(parseFeedSpec(feed), queue);
        std::this_thread::sleep_for(std::chrono::duration<double>(wait));
        const auto start = std::chrono::steady_clock::now();
        reader.reset();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    Warnings quiet;
    const std::string nobody = "ws://127.0.0.1:" + std::to_string(freeTcpPort());
    EXPECT_LT(timeToDestroy(nobody, 0.0), 0.5) << "before the first attempt";
    EXPECT_LT(timeToDestroy(nobody, 1.5), 0.5) << "waiting to try again";
    // An address nothing answers from (TEST-NET-1): the connect is still in flight.
    EXPECT_LT(timeToDestroy("ws://192.0.2.1:8765", 0.2), 0.5) << "connecting";
    FoxgloveServer server(CLIPHUD_SOURCE_DIR, {});
    ASSERT_NE(server.port(), 0) << server.error();
    EXPECT_LT(timeToDestroy("ws://127.0.0.1:" + std::to_string(server.port()), 1.5), 0.5)
        << "connected";
}

} // namespace
} // namespace cliphud::test
