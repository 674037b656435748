// Timed feeds end to end through TrackingSources on the scene clock (as `cliphud render`
// replays them): a 20 Hz feed shown at 60 fps glides along the analytic path, a lost second
// and a late burst are bridged by extrapolation and caught up without a jump, timed objects go
// stale and are removed, a recorded live feed replays with its arrival times, and a sender
// restarting its clock is followed.

#include "app/exit_codes.h"
#include "app/tracking/tracking_sources.h"
#include "render/log.h"
#include "render/scene/animation.h"
#include "render/scene/road_scenes.h"
#include "tests/support/run_command.h"
#include "tests/support/udp_sender.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <thread>

namespace cliphud {
namespace {

// Everything logged while it lives, warnings and information alike.
class LogCapture {
public:
    LogCapture() {
        setLogSink([this](LogLevel, std::string_view m) {
            std::lock_guard<std::mutex> lock(mMutex);
            mText += std::string(m) + "\n";
        });
    }
    ~LogCapture() { setLogSink({}); }
    std::string text() {
        std::lock_guard<std::mutex> lock(mMutex);
        return mText;
    }

private:
    std::mutex mMutex;
    std::string mText;
};

constexpr double kSpeed = 15.0;          // m/s along -Z
constexpr double kOrigin = 1765000000.0; // the sender's clock: Unix time

double analyticZ(double senderTime) {
    return -10.0 - kSpeed * (senderTime - kOrigin);
}

std::string carLine(double t, bool withVelocity) {
    nlohmann::json line = {{"id", "car"}, {"t", t}, {"position", {1.5, 0.8, analyticZ(t)}}};
    if (withVelocity) {
        line["velocity"] = {0.0, 0.0, -kSpeed};
    }
    return line.dump();
}

std::string writeFile(const std::string& name, const std::string& text) {
    std::string path = test::freshDir("timed_feed") + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

FeedSpec fileFeed(const std::string& path) {
    return parseFeedSpec("file:" + path);
}

struct Shown {
    std::vector<double> z; // the car's shown z per frame (NaN: no car)
    std::vector<bool> stale;
};

Shown replay(const std::string& path, int frames, double fps,
             const TrackingOptions& options = kTrackingDefaults) {
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    TrackingSources sources(scene, std::nullopt, fileFeed(path), FeedClock::Scene);
    Shown run;
    for (int i = 0; i < frames; ++i) {
        sources.update(scene, i / fps, options);
        const TrackedObject* car = sources.registry().find("car");
        run.z.push_back(car ? car->position.z : NAN);
        run.stale.push_back(car && car->stale);
    }
    return run;
}

TEST(TimedFeed, TwentyHertzAtSixtyFpsGlidesAlongTheAnalyticPath) {
    for (bool withVelocity : {false, true}) {
        std::string text;
        for (int k = 0; k <= 80; ++k) {
            text += carLine(kOrigin + k * 0.05, withVelocity) + "\n";
        }
        const std::string path = writeFile("twenty_hz.jsonl", text);
        const Shown run = replay(path, 200, 60.0);
        // The file's first time arrives at scene time 0, so the car is shown at sender time
        // kOrigin + s - delay; before that it is held at its first sample.
        const double delay = kTrackingDefaults.delay;
        for (int i = 0; i < 200; ++i) {
            const double s = i / 60.0;
            const double expected = analyticZ(kOrigin + std::max(0.0, s - delay));
            ASSERT_NEAR(run.z[std::size_t(i)], expected, 2e-3) << "frame " << i;
        }
        // Every frame past the hold moves the marker, by the same step each time (a 20 Hz feed
        // shown as 20 Hz steps would repeat each position three times).
        const double step = kSpeed / 60.0;
        for (int i = 8; i < 200; ++i) {
            const double d = run.z[std::size_t(i - 1)] - run.z[std::size_t(i)];
            ASSERT_NEAR(d, step, 2e-3) << "frame " << i << (withVelocity ? " (velocity)" : "");
        }
    }
}

// Writes a recording as --record-feed would: each line with the arrival we choose.
std::string recording(const std::vector<std::pair<double, double>>& arrivalsAndTimes) {
    std::string text;
    for (auto [arrival, t] : arrivalsAndTimes) {
        nlohmann::json rec = {{"arrival", arrival}, {"line", carLine(t, false)}};
        text += rec.dump() + "\n";
    }
    return text;
}

TEST(TimedFeed, ALostSecondAndALateBurstAreBridgedAndCaughtUpWithoutAJump) {
    std::vector<std::pair<double, double>> messages;
    for (int k = 0; k < 40; ++k) { // 0 .. 1.95 s on time (2 ms network delay)
        messages.push_back({k * 0.05 + 0.002, kOrigin + k * 0.05});
    }
    // 2.0 .. 2.95 s lost. Then 3.0 .. 3.45 arrive together at 3.5 s, and the feed goes on.
    for (int k = 60; k < 70; ++k) {
        messages.push_back({3.5, kOrigin + k * 0.05});
    }
    for (int k = 70; k < 120; ++k) {
        messages.push_back({k * 0.05 + 0.002, kOrigin + k * 0.05});
    }
    const std::string path = writeFile("lost_and_late.jsonl", recording(messages));
    const Shown run = replay(path, 360, 60.0);
    const double step = kSpeed / 60.0;
    double worstStep = 0.0;
    for (int i = 2; i < 360; ++i) { // frame 0 is before the first arrival
        const double d = run.z[std::size_t(i - 1)] - run.z[std::size_t(i)];
        EXPECT_GE(d, -1e-6) << "frame " << i << ": the car went backwards";
        worstStep = std::max(worstStep, d);
    }
    // The extrapolation is capped at 1 s, so the car waits 0.45 s at sender time 2.95 until
    // the burst; the correction of ~7 m when data returns is spread over frames, not one jump.
    EXPECT_LT(worstStep, 3.0 * step);
    // While the second is lost, the car is continued with its velocity (exact on a straight
    // line) up to the cap.
    const double delay = kTrackingDefaults.delay + 0.002; // and the least network delay
    for (double shownAt : {2.3, 2.9}) {                   // up to 0.85 s past the last sample
        EXPECT_NEAR(run.z[std::size_t(shownAt * 60)], analyticZ(kOrigin + shownAt - delay), 1e-2);
    }
    // Caught up: 1.5 s after the burst (six time constants of the correction), on the path.
    for (int i = int(5.0 * 60); i < 360; ++i) {
        const double s = i / 60.0;
        ASSERT_NEAR(run.z[std::size_t(i)], analyticZ(kOrigin + s - delay), 2e-2) << "frame " << i;
    }
}

TEST(TimedFeed, SilentObjectsGoStaleThenAreRemoved) {
    std::string text;
    for (int k = 0; k < 20; ++k) {
        text += carLine(kOrigin + k * 0.05, false) + "\n";
    }
    const std::string path = writeFile("falls_silent.jsonl", text);
    TrackingOptions options;
    options.staleAfter = 1.0f;
    options.removeAfter = 3.0f;
    const Shown run = replay(path, 360, 60.0, options);
    // The last update arrives at 0.95 s.
    EXPECT_FALSE(run.stale[std::size_t(1.9 * 60)]);
    EXPECT_TRUE(run.stale[std::size_t(2.0 * 60)]);
    EXPECT_FALSE(std::isnan(run.z[std::size_t(3.9 * 60)]));
    EXPECT_TRUE(std::isnan(run.z[std::size_t(4.0 * 60)]));
}

TEST(TimedFeed, UntimedLinesBehaveAsBeforeAndNeverGoStale) {
    const std::string path =
        writeFile("untimed.jsonl", "{\"id\": \"car\", \"position\": [1, 0, -30]}\n");
    const Shown run = replay(path, 600, 60.0);
    EXPECT_EQ(run.z.back(), -30.0);
    EXPECT_FALSE(run.stale.back());
}

TEST(TimedFeed, ASenderRestartingItsClockIsFollowed) {
    std::string text;
    for (int k = 0; k < 40; ++k) {
        text += carLine(kOrigin + k * 0.05, false) + "\n";
    }
    std::vector<std::pair<double, double>> restarted;
    std::string rec;
    for (int k = 0; k < 40; ++k) { // the sender restarts at t = 0, at our 2.0 s
        nlohmann::json line = {{"id", "car"}, {"t", k * 0.05}, {"position", {0, 0, -k * 0.5}}};
        rec += nlohmann::json{{"arrival", 2.0 + k * 0.05}, {"line", line.dump()}}.dump() + "\n";
    }
    std::string first;
    for (int k = 0; k < 40; ++k) {
        first += nlohmann::json{{"arrival", k * 0.05}, {"line", carLine(kOrigin + k * 0.05, false)}}
                     .dump() +
                 "\n";
    }
    const std::string path = writeFile("restart.jsonl", first + rec);
    LogCapture log;
    const Shown run = replay(path, 300, 60.0);
    // Two seconds after the restart the car follows the new clock: sender time s - 2 - 0.1.
    const double s = 4.5;
    EXPECT_NEAR(run.z[std::size_t(s * 60)], -(s - 2.0 - 0.1) * 10.0, 2e-2);
    EXPECT_NE(log.text().find("restarted"), std::string::npos);
}

TEST(TimedFeed, ReplaysAreIdenticalRunToRun) {
    std::string text;
    for (int k = 0; k <= 40; ++k) {
        text += carLine(kOrigin + k * 0.05 + 0.013 * std::sin(k), true) + "\n";
    }
    const std::string path = writeFile("jittered.jsonl", text);
    const Shown a = replay(path, 150, 60.0), b = replay(path, 150, 60.0);
    for (std::size_t i = 0; i < a.z.size(); ++i) {
        ASSERT_EQ(a.z[i], b.z[i]) << i; // bit for bit
    }
}

bool waitFor(const std::function<bool()>& done) {
    for (int i = 0; i < 400 && !done(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return done();
}

TEST(TimedFeed, ARecordedLiveFeedReplaysWithItsArrivals) {
    const std::string dir = test::freshDir("timed_feed_record");
    const std::string path = dir + "/live.jsonl";
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    {
        FeedSpec udp = parseFeedSpec("udp:9");
        udp.port = 0; // any free port
        TrackingSources live(scene, std::nullopt, udp, FeedClock::Steady, path);
        test::UdpSender sender(live.feed()->port());
        for (int k = 0; k < 5; ++k) {
            ASSERT_TRUE(sender.send(carLine(kOrigin + k * 0.05, false)));
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        ASSERT_TRUE(sender.send("not json"));
        ASSERT_TRUE(waitFor([&] { return live.feed()->lines() == 6; }));
    }
    std::ifstream in(path);
    std::string line;
    std::vector<double> arrivals;
    while (std::getline(in, line)) {
        nlohmann::json rec = nlohmann::json::parse(line);
        arrivals.push_back(rec["arrival"].get<double>());
        EXPECT_TRUE(rec["line"].is_string());
    }
    ASSERT_EQ(arrivals.size(), 6u); // the malformed line is recorded too: it was received
    EXPECT_EQ(arrivals[0], 0.0);
    for (std::size_t i = 1; i < arrivals.size(); ++i) {
        EXPECT_GT(arrivals[i], arrivals[i - 1]);
    }
    // Replayed on the scene clock, the car appears only once its first arrival has passed.
    LogCapture log;
    TrackingSources replayed(scene, std::nullopt, fileFeed(path), FeedClock::Scene);
    replayed.update(scene, arrivals[4] + 0.5);
    ASSERT_TRUE(replayed.registry().find("car"));
    EXPECT_NE(log.text().find("line 6: not valid JSON"), std::string::npos) << log.text();
}

TEST(TimedFeed, BadFilesAndRecordsAreOneLineErrors) {
    EXPECT_THROW(TrackingSources(wetRoadScene(), std::nullopt, fileFeed("/nonexistent/x.jsonl"),
                                 FeedClock::Scene),
                 BadInputError);
    const std::string path =
        writeFile("bad_records.jsonl", "{\"arrival\": \"soon\", \"line\": \"{}\"}\n"
                                       "{\"arrival\": 1, \"osi\": \"***\"}\n"
                                       "{\"arrival\": 1, \"line\": 5}\n");
    LogCapture log;
    Scene scene = wetRoadScene();
    TrackingSources replayed(scene, std::nullopt, fileFeed(path), FeedClock::Scene);
    replayed.update(scene, 10.0);
    EXPECT_TRUE(replayed.replay()->finished());
    EXPECT_EQ(replayed.replay()->malformed(), 3u);
    EXPECT_NE(log.text().find("line 1: a record needs a finite"), std::string::npos);
    EXPECT_NE(log.text().find("line 2: osi: expected the base64"), std::string::npos);
    EXPECT_NE(log.text().find("line 3: line: expected the feed line"), std::string::npos);
}

} // namespace
} // namespace cliphud

namespace cliphud {
namespace {

TEST(TrackedObjectsLifetime, AnObjectGoesALifetimeAfterItsUpdateUnlessRenewed) {
    Scene scene = wetRoadScene();
    TrackedObjects registry;
    registry.reset(scene, {});
    TrackUpdate sign;
    sign.id = "fox:sign";
    sign.position = glm::vec3(0, 1, -20);
    sign.lifetime = 2.0;
    ASSERT_EQ(registry.apply(scene, sign, 10.0), "");
    TrackUpdate relabel; // no lifetime: keeps the expiry at 12 s
    relabel.id = "fox:sign";
    relabel.label = "Sign";
    ASSERT_EQ(registry.apply(scene, relabel, 11.0), "");
    TrackingFrame frame;
    frame.now = 11.9;
    registry.frame(scene, frame);
    ASSERT_TRUE(registry.find("fox:sign"));
    frame.now = 12.1;
    registry.frame(scene, frame);
    EXPECT_FALSE(registry.find("fox:sign"));

    ASSERT_EQ(registry.apply(scene, sign, 20.0), "");
    TrackUpdate renew = sign;
    renew.lifetime = 5.0;
    ASSERT_EQ(registry.apply(scene, renew, 21.0), "");
    frame.now = 25.5;
    registry.frame(scene, frame);
    EXPECT_TRUE(registry.find("fox:sign"));
}

TEST(TrackedObjectsLifetime, RemoveAllDropsEveryObjectWithThePrefixOnly) {
    Scene scene = wetRoadScene();
    TrackedObjects registry;
    registry.reset(scene, {});
    const std::size_t sceneObjects = registry.objects().size();
    for (const char* id : {"fox:a", "fox:b", "osi:7", "fox"}) {
        TrackUpdate u;
        u.id = id;
        u.position = glm::vec3(0);
        ASSERT_EQ(registry.apply(scene, u), "");
    }
    TrackUpdate all;
    all.id = "fox:";
    all.remove = true;
    all.removeAll = true;
    ASSERT_EQ(registry.apply(scene, all), "");
    EXPECT_FALSE(registry.find("fox:a") || registry.find("fox:b"));
    EXPECT_TRUE(registry.find("osi:7") && registry.find("fox"));
    EXPECT_EQ(registry.objects().size(), sceneObjects + 2);
}

} // namespace
} // namespace cliphud
