// --tracks and --feed through the cliphud binary: bad tracks files exit with 3 and one line
// naming the file and the field, before any window or GL context; a bad --feed is a usage
// error; a feed on standard input that ends at once does not end the render.

#include "tests/support/run_command.h"
#include "tests/support/udp_sender.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

namespace cliphud::test {
namespace {

const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

TEST(TrackingCli, BadTracksFilesExitWith3AndNameFileAndField) {
    std::string dir = freshDir("tracking_cli_bad");
    struct Case {
        std::string name;
        std::string text;
        std::string mentions;
    } cases[] = {
        {"broken.json", "{\"objects\": [", "broken.json: not valid JSON"},
        {"position.json",
         R"({"objects": [{"id": "a", "position": [0, 0, 0]}, {"id": "b"}, {"id": "c"},
                         {"id": "d", "position": [1, "x", 3]}]})",
         "position.json: objects[3].position: expected an array of 3 finite numbers"},
        {"node.json", R"({"objects": [{"id": "a", "node": "tractor"}]})",
         "node.json: objects[0].node: no node named 'tractor' in the scene"},
        {"new.json", R"({"objects": [{"id": "a", "label": "no place"}]})",
         "new.json: objects[0].position: a new object needs a position or a node"},
        {"missing.json", "", "missing.json: "},
    };
    for (const Case& c : cases) {
        std::string path = dir + "/" + c.name;
        if (!c.text.empty()) {
            writeText(path, c.text);
        }
        for (const std::string& cmd :
             {"render --out " + dir + "/o --size 32x18 --tracks ", std::string("view --tracks ")}) {
            CommandResult r = runCliphud(cmd + path, kNoDisplay);
            EXPECT_EQ(r.exitCode, 3) << cmd << path << ": " << r.err;
            EXPECT_NE(r.err.find(dir + "/" + c.mentions), std::string::npos) << r.err;
            EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected: " << r.err;
        }
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/o/frame_00000.png"));
}

TEST(TrackingCli, BadFeedIsAUsageError) {
    for (const char* feed : {"tcp:9000", "udp:0", "udp:70000", "stdin2", "udp:1.2.3:9000",
                             "osi+udp:", "file:", "ws://host", "ws://:80", "ws://h:99999/x"}) {
        for (const std::string cmd : {"render --out x --feed ", "view --feed "}) {
            CommandResult r = runCliphud(cmd + feed, kNoDisplay);
            EXPECT_EQ(r.exitCode, 2) << cmd << feed << ": " << r.err;
            EXPECT_NE(r.err.find("--feed: expected stdin, udp:[ADDR:]PORT, "
                                 "osi+udp:[ADDR:]PORT[,OPTIONS], file:PATH[,OPTIONS] or "
                                 "ws://HOST:PORT[/TOPIC]"),
                      std::string::npos)
                << r.err;
        }
    }
}

TEST(TrackingCli, GoodTracksFileAndAFeedThatEndsAtOnceRender) {
    std::string dir = freshDir("tracking_cli_good");
    CommandResult r = runCliphud(
        "render --out " + dir + " --size 64x36 --frames 2 --tracks " +
            shellQuote(std::string(CLIPHUD_SOURCE_DIR) + "/assets/tracks/road_extra.json") +
            " --feed stdin",
        kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("wrote 2 frames"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("feed stdin: listening"), std::string::npos) << r.err;
}

TEST(TrackingCli, ViewerRunsWithATracksFileAndAStdinFeed) {
    ASSERT_EQ(runShell("command -v xvfb-run").exitCode, 0) << "xvfb-run is missing";
    std::string feed = "{\"id\": \"buoy\", \"kind\": \"waypoint\", \"position\": [0, 0, -80]}\n"
                       "not json\n{\"id\": \"buoy\", \"remove\": true}\n";
    CommandResult r =
        runShell("printf '" + feed + "' | xvfb-run -a -s '-screen 0 640x360x24' " +
                 shellQuote(CLIPHUD_EXE) + " view --size 160x90 --frames 5 --tracks " +
                 shellQuote(std::string(CLIPHUD_SOURCE_DIR) + "/assets/tracks/road_extra.json") +
                 " --feed stdin");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("feed stdin: listening"), std::string::npos) << r.err;
}

// "A marker moved from another process": this test process sends a moving object
// over UDP while `cliphud render` runs, and the markers file shows it at changing distances.
TEST(TrackingCli, UdpFeedFromAnotherProcessMovesAMarkerInRender) {
    int port = 0;
    int probe = bindFreeLoopbackPort(port);
    ASSERT_GE(probe, 0);
    close(probe); // free again for cliphud to bind

    std::atomic<bool> done{false};
    std::thread sender([&] {
        UdpSender udp(port);
        for (int k = 0; !done.load(); ++k) {
            udp.send("{\"id\": \"probe\", \"kind\": \"drone\", \"position\": [0, 2, " +
                     std::to_string(-20.0 - 0.5 * (k % 200)) + "]}\n");
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    });
    std::string dir = freshDir("tracking_cli_udp");
    CommandResult r = runCliphud("render --out " + dir + " --size 32x18 --frames 300 --feed udp:" +
                                     std::to_string(port) + " --markers " + dir + "/m.jsonl",
                                 kNoDisplay);
    done.store(true);
    sender.join();
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir + "/m.jsonl");
    std::set<double> distances;
    std::string line;
    while (std::getline(in, line)) {
        const nlohmann::json frame = nlohmann::json::parse(line);
        for (const auto& o : frame["objects"]) {
            if (o["id"] == "probe") {
                distances.insert(o["distance"].get<double>());
            }
        }
    }
    EXPECT_GE(distances.size(), 2u) << "the probe never showed up or never moved";
}

TEST(TrackingCli, BusyUdpPortIsARuntimeFailure) {
    int busy = 0;
    int fd = bindFreeLoopbackPort(busy); // held open: the port is taken
    ASSERT_GE(fd, 0);
    std::string port = std::to_string(busy);
    CommandResult r = runCliphud("render --out " + freshDir("tracking_cli_busy") +
                                     " --size 32x18 --feed udp:" + port,
                                 kNoDisplay);
    close(fd);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("cannot listen on 127.0.0.1:" + port), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test
