// The live feed end to end in one process: a pipe standing in for standard input (with EOF),
// UDP datagrams sent to the running reader, the registry changing, and prompt shutdown while
// the reader waits for input. Waits are for a condition, with a generous deadline; nothing
// here measures time.

#include "app/exit_codes.h"
#include "app/tracking/feed_reader.h"
#include "app/tracking/tracking_sources.h"
#include "render/log.h"
#include "render/scene/animation.h"
#include "render/scene/road_scenes.h"
#include "tests/support/udp_sender.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <thread>

namespace cliphud {
namespace {

// Captures warnings for the test's lifetime.
class LogCapture {
public:
    LogCapture() {
        setLogSink([this](LogLevel level, std::string_view m) {
            std::lock_guard<std::mutex> lock(mMutex);
            mLines.push_back(std::string(logLevelName(level)) + ": " + std::string(m));
        });
    }
    ~LogCapture() { setLogSink({}); }
    std::vector<std::string> lines() {
        std::lock_guard<std::mutex> lock(mMutex);
        return mLines;
    }
    std::size_t count(const std::string& part) {
        std::size_t n = 0;
        for (const std::string& l : lines()) {
            n += l.find(part) != std::string::npos ? 1 : 0;
        }
        return n;
    }

private:
    std::mutex mMutex;
    std::vector<std::string> mLines;
};

template <class Condition> bool waitFor(Condition done) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!done()) {
        if (std::chrono::steady_clock::now() > deadline) {
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

void writeAll(int fd, const std::string& text) {
    std::size_t off = 0;
    while (off < text.size()) {
        ssize_t n = write(fd, text.data() + off, text.size() - off);
        ASSERT_GT(n, 0);
        off += std::size_t(n);
    }
}

using test::UdpSender;

TEST(FeedSpec, ParsesStdinAndUdpPorts) {
    EXPECT_EQ(parseFeedSpec("stdin").source, FeedSpec::Source::Stream);
    EXPECT_EQ(parseFeedSpec("stdin").name(), "stdin");
    FeedSpec udp = parseFeedSpec("udp:9000");
    EXPECT_EQ(udp.source, FeedSpec::Source::Udp);
    EXPECT_EQ(udp.port, 9000);
    EXPECT_EQ(udp.name(), "udp:9000");
    for (const char* bad :
         {"udp:", "udp:0", "udp:65536", "udp:-1", "udp:12ab", "tcp:9000", "", "udp:99999999999"}) {
        EXPECT_THROW(parseFeedSpec(bad), UsageError) << bad;
    }
}

TEST(FeedReader, StdinPipeUpdatesTheRegistryAndEndsAtEof) {
    LogCapture log;
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    FeedSpec spec;
    spec.fd = fds[0];
    TrackingSources sources(scene, std::nullopt, spec);
    ASSERT_TRUE(sources.feed());
    writeAll(fds[1], "{\"id\": \"car7\", \"label\": \"Car 7\", \"position\": [1, 0, -40]}\n");
    writeAll(fds[1], "this is not json\n\n");
    // A line split across two writes is still one line.
    writeAll(fds[1], "{\"id\": \"car7\", \"posi");
    writeAll(fds[1], "tion\": [1, 0, -45]}\n{\"id\": \"hazard cone\", \"remove\": true}\n");
    writeAll(fds[1], "{\"id\": \"late\", \"position\": [0, 0, 1]}"); // no final newline
    close(fds[1]);
    ASSERT_TRUE(waitFor([&] { return sources.feed()->finished(); }));
    sources.update(scene); // the reader has finished: everything it read is queued
    const TrackedObject* car = sources.registry().find("car7");
    ASSERT_TRUE(car);
    EXPECT_EQ(car->label, "Car 7");
    EXPECT_EQ(car->position, glm::vec3(1, 0, -45));
    EXPECT_FALSE(sources.registry().find("hazard cone"));
    EXPECT_TRUE(sources.registry().find("late"));
    EXPECT_TRUE(sources.registry().find("car red")); // the scene's own are still there
    EXPECT_EQ(sources.feed()->lines(), 6u);
    EXPECT_EQ(sources.feed()->malformed(), 1u);
    EXPECT_EQ(log.count("feed fd " + std::to_string(fds[0]) + " line 2: not valid JSON"), 1u);
    EXPECT_EQ(log.count("end of input after 6 lines (1 malformed)"), 1u);
    // The app goes on after EOF: frames keep working.
    animateScene(scene, 1.0f);
    EXPECT_EQ(sources.update(scene).size(), 6u);
    close(fds[0]);
}

TEST(FeedReader, AnOverlongStreamLineIsOneErrorAndTheNextLineStillCounts) {
    LogCapture log;
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    UpdateQueue queue;
    {
        FeedSpec spec;
        spec.fd = fds[0];
        FeedReader reader(spec, queue);
        std::thread writer([&] {
            writeAll(fds[1], "{\"id\": \"a\", \"label\": \"" + std::string(300000, 'x') +
                                 "\"}\n{\"id\": \"b\", \"position\": [1, 2, 3]}\n");
            close(fds[1]);
        });
        writer.join();
        ASSERT_TRUE(waitFor([&] { return reader.finished(); }));
        EXPECT_EQ(reader.lines(), 2u);
        EXPECT_EQ(reader.malformed(), 1u);
    }
    EXPECT_EQ(log.count("line 1: line too long"), 1u);
    std::vector<FeedItem> taken;
    ASSERT_TRUE(queue.tryTakeAll(taken));
    ASSERT_EQ(taken.size(), 1u);
    EXPECT_EQ(taken[0].update.id, "b");
    EXPECT_EQ(taken[0].origin, "feed fd " + std::to_string(fds[0]) + " line 2");
    close(fds[0]);
}

TEST(FeedReader, AClosedStdinEndsTheFeedInsteadOfSpinning) {
    const int notOpen = 1000; // high enough that nothing the reader opens can reuse it
    ASSERT_EQ(fcntl(notOpen, F_GETFD), -1);
    UpdateQueue queue;
    FeedSpec spec;
    spec.fd = notOpen;
    FeedReader reader(spec, queue);
    EXPECT_TRUE(waitFor([&] { return reader.finished(); }));
}

TEST(FeedReader, AFloodOfGarbageIsRateLimitedInTheLog) {
    LogCapture log;
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    UpdateQueue queue;
    {
        FeedSpec spec;
        spec.fd = fds[0];
        FeedReader reader(spec, queue);
        std::thread writer([&] {
            std::string garbage;
            for (int i = 0; i < 2000; ++i) {
                garbage += "{\"id\": " + std::to_string(i) + "}\n";
            }
            writeAll(fds[1], garbage);
            close(fds[1]);
        });
        writer.join();
        ASSERT_TRUE(waitFor([&] { return reader.finished(); }));
    } // the reader has stopped: everything it logs is logged
    EXPECT_LE(log.count(": id: expected a non-empty string"), 50u);
    EXPECT_GE(log.count(": id: expected a non-empty string"), 1u);
    EXPECT_GE(log.count("more malformed lines skipped without a message"), 1u);
    EXPECT_EQ(log.count("end of input after 2000 lines (2000 malformed)"), 1u);
    std::vector<FeedItem> taken;
    ASSERT_TRUE(queue.tryTakeAll(taken));
    EXPECT_TRUE(taken.empty());
    close(fds[0]);
}

TEST(FeedReader, UdpDatagramsChangeTheRegistry) {
    LogCapture log;
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    FeedSpec spec;
    spec.source = FeedSpec::Source::Udp;
    spec.port = 0; // any free port
    TrackingSources sources(scene, std::nullopt, spec);
    ASSERT_TRUE(sources.feed());
    int port = sources.feed()->port();
    ASSERT_GT(port, 0);
    EXPECT_EQ(sources.feed()->name(), "udp:" + std::to_string(port));
    UdpSender sender(port);
    auto has = [&](const char* id) {
        sources.update(scene);
        return sources.registry().find(id) != nullptr;
    };

    ASSERT_TRUE(sender.send(R"({"id": "truck", "kind": "vehicle", "position": [3, 0, -60]})"));
    ASSERT_TRUE(waitFor([&] { return has("truck"); }));
    EXPECT_EQ(sources.registry().find("truck")->position, glm::vec3(3, 0, -60));

    // Several lines in one datagram, then a move and a removal.
    ASSERT_TRUE(sender.send(
        "{\"id\": \"a\", \"position\": [0, 0, 0]}\n{\"id\": \"b\", \"position\": [1, 1, "
        "1]}\n"));
    ASSERT_TRUE(waitFor([&] { return has("a") && has("b"); }));
    ASSERT_TRUE(sender.send("garbage"));
    ASSERT_TRUE(sender.send(R"({"id": "truck", "position": [3, 0, -70]})"));
    ASSERT_TRUE(waitFor([&] {
        sources.update(scene);
        return sources.registry().find("truck")->position.z == -70.0f;
    }));
    ASSERT_TRUE(sender.send(R"({"id": "truck", "remove": true})"));
    ASSERT_TRUE(waitFor([&] { return !has("truck"); }));
    // A new id without a position is found by the registry, not the parser; also reported.
    ASSERT_TRUE(sender.send(R"({"id": "nowhere", "label": "x"})"));
    ASSERT_TRUE(waitFor([&] {
        sources.update(scene);
        return log.count("new object needs a position") == 1;
    }));
    EXPECT_FALSE(sources.registry().find("nowhere"));
    EXPECT_EQ(sources.feed()->malformed(), 1u);
    EXPECT_EQ(log.count("feed udp:" + std::to_string(port) + " line 4: not valid JSON"), 1u);
    EXPECT_FALSE(sources.feed()->finished());
}

TEST(FeedReader, BusyPortIsARuntimeErrorNamingIt) {
    FeedSpec spec;
    spec.source = FeedSpec::Source::Udp;
    UpdateQueue queue;
    FeedReader first(spec, queue);
    spec.port = first.port();
    try {
        FeedReader second(spec, queue);
        FAIL() << "bound the same port twice";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(
            std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(spec.port)),
            std::string::npos)
            << e.what();
    }
}

TEST(FeedReader, StopsWhileBlockedOnARead) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    UpdateQueue queue;
    {
        FeedSpec spec;
        spec.fd = fds[0];
        FeedReader reader(spec, queue);
        writeAll(fds[1], "{\"id\": \"half a li"); // the reader now waits for the rest
        EXPECT_FALSE(reader.finished());
    } // must return although the writer never closes: the self-pipe wakes the reader
    close(fds[1]);
    close(fds[0]);
}

} // namespace
} // namespace cliphud
