// The `--markers` file's lines (app/io/markers_file.h): "stale" on every marker, true for a
// stale object; "bounds" only for a marker drawn as a bracket; and a MarkersFile written and
// finished holds one line per frame.

#include "app/io/markers_file.h"
#include "overlay/marker_layout.h"
#include "tests/support/hud_camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace cliphud::test {
namespace {

const glm::vec3 kEye(0.0f, 1.2f, 0.0f);

HudCamera camera() {
    return forwardCamera(kEye);
}

std::vector<TrackedObject> objects() {
    std::vector<TrackedObject> list(3);
    list[0].id = "fresh car";
    list[0].position = glm::vec3(-2, 1, -20);
    list[0].halfExtent = glm::vec3(0.95f, 0.8f, 2.25f);
    list[1].id = "stale car";
    list[1].position = glm::vec3(2, 1, -20);
    list[1].halfExtent = glm::vec3(0.95f, 0.8f, 2.25f);
    list[1].stale = true;
    list[2].id = "stale waypoint";
    list[2].kind = "waypoint";
    list[2].position = glm::vec3(0, 1, -50);
    list[2].stale = true;
    return list;
}

TEST(MarkersFile, WritesStaleForEveryMarkerAndBoundsForBrackets) {
    const std::vector<TrackedObject> o = objects();
    MarkerLayout layout;
    const std::vector<PlacedMarker>& m = layout.update(o, camera(), {});
    const nlohmann::json line = nlohmann::json::parse(markersLine(3, 0.05, o, m));
    EXPECT_EQ(line["frame"], 3);
    const nlohmann::json& list = line["objects"];
    ASSERT_EQ(list.size(), 3u);
    EXPECT_EQ(list[0]["stale"], false);
    EXPECT_EQ(list[1]["stale"], true);
    EXPECT_EQ(list[2]["stale"], true);
    ASSERT_TRUE(list[0].contains("bounds"));
    const std::vector<float> b = list[0]["bounds"].get<std::vector<float>>();
    ASSERT_EQ(b.size(), 4u);
    EXPECT_EQ(b[0], m[0].boundsMin.x);
    EXPECT_EQ(b[1], m[0].boundsMin.y);
    EXPECT_EQ(b[2], m[0].boundsMax.x);
    EXPECT_EQ(b[3], m[0].boundsMax.y);
    EXPECT_LT(b[0], b[2]);
    EXPECT_TRUE(list[1].contains("bounds"));
    EXPECT_FALSE(list[2].contains("bounds")); // a point: a ring, no bracket
}

TEST(MarkersFile, FinishedFileHasOneLinePerFrame) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("cliphud_markers_" + std::to_string(::getpid()) + ".jsonl"))
                                 .string();
    const std::vector<TrackedObject> o = objects();
    MarkerLayout layout;
    {
        MarkersFile file(path);
        for (int frame = 0; frame < 2; ++frame) {
            file.write(frame, frame / 60.0, o, layout.update(o, camera(), {}));
        }
        file.finish();
    }
    std::ifstream in(path);
    std::string text;
    int lines = 0;
    while (std::getline(in, text)) {
        const nlohmann::json line = nlohmann::json::parse(text);
        EXPECT_EQ(line["objects"][1]["stale"], true);
        ++lines;
    }
    EXPECT_EQ(lines, 2);
    std::filesystem::remove(path);
}

} // namespace
} // namespace cliphud::test
