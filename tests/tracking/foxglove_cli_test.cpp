// `cliphud render --feed ws://127.0.0.1:PORT/scene` against a real Foxglove WebSocket server
// (scripts/node/foxglove_scene_server.mjs): from --markers, the scripted car appears exactly
// where a tracks-file reference at the mapped scene position is drawn, drives away along the
// road, is removed by the deletion while the server's other entity stays, and comes back on
// the next cycle; the decoy topic never shows.

#include "tests/support/foxglove_server.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

struct Seen {
    std::vector<float> screen;
    double distance = 0;
    std::string label;
};

std::optional<Seen> find(const nlohmann::json& frame, const std::string& id) {
    for (const auto& o : frame["objects"]) {
        if (o["id"] == id) {
            return Seen{o["screen"].get<std::vector<float>>(), o["distance"].get<double>(),
                        o.value("label", "")};
        }
    }
    return std::nullopt;
}

TEST(FoxgloveCli, RenderShowsTheScriptedCarWhereTheScriptPutItAndTheDeletionRemovesIt) {
    // Cycles of 1.8 s, so that a render slowed down by a busy machine still sees two.
    FoxgloveServer server(CLIPHUD_SOURCE_DIR, {"--decoys", "--hold", "0.3", "--drive", "1.0",
                                               "--speed", "40", "--gone", "0.5"});
    ASSERT_NE(server.port(), 0) << server.error();
    const std::string dir = freshDir("foxglove_cli");
    // Foxglove (30, -2, 0.75) and (70, -2, 0.75) in scene axes: where the car holds, and where
    // its drive at 40 m/s for 1 s ends.
    std::ofstream(dir + "/refs.json") << R"({"objects": [
        {"id": "ref hold", "position": [2, 0.75, -30]},
        {"id": "ref end", "position": [2, 0.75, -70]}]})";
    CommandResult r =
        runCliphud("render --size 160x90 --frames 300 --tracks " + dir +
                       "/refs.json --feed ws://127.0.0.1:" + std::to_string(server.port()) +
                       "/scene --markers " + dir + "/m.jsonl",
                   "env -u DISPLAY -u WAYLAND_DISPLAY");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("subscribed to /scene (channel "), std::string::npos) << r.err;

    std::ifstream in(dir + "/m.jsonl");
    std::string line;
    int frames = 0, held = 0, removedWhileSignStays = 0, backAfterRemoval = 0;
    bool seen = false, removed = false;
    int cycle = -1;
    double last = 0.0, farthest = 0.0;
    double endDistance = 0.0, holdDistance = 0.0;
    while (std::getline(in, line)) {
        const nlohmann::json frame = nlohmann::json::parse(line);
        ++frames;
        std::optional<Seen> car = find(frame, "fox:car");
        std::optional<Seen> sign = find(frame, "fox:sign");
        std::optional<Seen> hold = find(frame, "ref hold");
        std::optional<Seen> end = find(frame, "ref end");
        ASSERT_TRUE(hold && end);
        holdDistance = hold->distance;
        endDistance = end->distance;
        EXPECT_FALSE(find(frame, "fox:decoy")) << "frame " << frames << ": the /other topic";
        if (!car) {
            removedWhileSignStays += seen && sign.has_value();
            removed = removed || seen;
            continue;
        }
        // The label names the script's cycle: a slow frame may skip from one cycle's drive
        // into the next one's.
        int now = -1;
        ASSERT_EQ(std::sscanf(car->label.c_str(), "Car 1 (cycle %d)", &now), 1) << car->label;
        if (std::fabs(car->distance - hold->distance) < 0.01) {
            ++held;
            // The same point on screen as the reference at the mapped position.
            EXPECT_NEAR(car->screen[0], hold->screen[0], 0.01) << "frame " << frames;
            EXPECT_NEAR(car->screen[1], hold->screen[1], 0.01) << "frame " << frames;
            backAfterRemoval += removed;
        } else if (now == cycle) {
            // Driving away from the camera.
            EXPECT_GE(car->distance, last - 1e-3) << "frame " << frames;
        }
        // Never past the drive's end.
        EXPECT_LE(car->distance, end->distance + 0.01) << "frame " << frames;
        farthest = std::max(farthest, car->distance);
        last = car->distance;
        cycle = now;
        seen = true;
    }
    EXPECT_EQ(frames, 300);
    EXPECT_GT(held, 0) << "the car never stood where the script put it";
    EXPECT_GT(farthest, holdDistance + 0.5 * (endDistance - holdDistance))
        << "the car never drove half way";
    EXPECT_GT(removedWhileSignStays, 0) << "the deletion did not remove the car";
    EXPECT_GT(backAfterRemoval, 0) << "the car did not come back on the next cycle";
}

} // namespace
} // namespace cliphud::test
