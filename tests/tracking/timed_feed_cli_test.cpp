// A timed feed replayed by `cliphud render --feed file:`: the feed clock is the scene clock,
// so two runs write byte-identical images and markers, and a 20 Hz feed rendered at 60 fps
// moves its marker every frame by a smoothly changing step (no 20 Hz staircase).

#include "tests/support/read_file.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace cliphud::test {
namespace {

TEST(TimedFeedCli, ReplayRendersByteIdenticallyAndGlidesAtSixtyFps) {
    const std::string dir = freshDir("timed_feed_cli");
    {
        std::ofstream feed(dir + "/car.jsonl");
        for (int k = 0; k <= 40; ++k) {
            const double t = 1765000000.0 + k * 0.05;
            feed << nlohmann::json{{"id", "car"},
                                   {"t", t},
                                   {"position", {1.5, 0.8, -10.0 - 15.0 * k * 0.05}},
                                   {"size", {1.9, 1.5, 4.5}}}
                        .dump()
                 << "\n";
        }
    }
    for (const char* run : {"a", "b"}) {
        const CommandResult r = runCliphud(
            "render --feed file:" + dir + "/car.jsonl --fps 60 --frames 30 --size 160x90 --out " +
            dir + "/" + run + " --markers " + dir + "/" + run + ".jsonl");
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    EXPECT_EQ(readFile(dir + "/a.jsonl"), readFile(dir + "/b.jsonl"));
    for (int i = 0; i < 30; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05d.png", i);
        ASSERT_EQ(readFile(dir + "/a" + name), readFile(dir + "/b" + name)) << name;
    }
    std::vector<double> ys;
    std::ifstream markers(dir + "/a.jsonl");
    std::string line;
    while (std::getline(markers, line)) {
        const nlohmann::json frame = nlohmann::json::parse(line);
        for (const auto& o : frame["objects"]) {
            if (o["id"] == "car") {
                ys.push_back(o["screen"][1].get<double>());
            }
        }
    }
    ASSERT_EQ(ys.size(), 30u);
    // Held at its first sample for tracking.delay (0.1 s, 6 frames), then moving every frame:
    // the car drives away, so its marker rises; the step shrinks slowly with distance.
    for (std::size_t i = 8; i < ys.size(); ++i) {
        const double step = ys[i - 1] - ys[i];
        const double previous = ys[i - 2] - ys[i - 1];
        EXPECT_GT(step, 0.0) << "frame " << i << " repeats or reverses";
        EXPECT_NEAR(step, previous, 0.1 * previous) << "frame " << i;
    }
}

} // namespace
} // namespace cliphud::test
