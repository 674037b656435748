// Tracks files: a good file parses field by field; every bad field gets its one-line message
// naming the file, the entry and the field.

#include "app/exit_codes.h"
#include "app/tracking/tracks_file.h"

#include <gtest/gtest.h>

#include <string>

namespace cliphud {
namespace {

std::string errorOf(const std::string& text) {
    try {
        parseTracksFile(text, "tracks.json");
    } catch (const BadInputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(TracksFile, GoodFile) {
    auto entries = parseTracksFile(R"js({"objects": [
        {"id": "exit4b", "label": "Exit 4b", "kind": "waypoint", "position": [1.9, 0, -200],
         "colour": [0.2, 1, 0.4], "priority": 2, "halfExtent": [2, 3, 0.5]},
        {"id": "car red", "label": "Car 12 (file)"},
        {"id": "van", "node": "van white"}
    ]})js",
                                   "tracks.json");
    ASSERT_EQ(entries.size(), 3u);
    const TrackUpdate& a = entries[0].update;
    EXPECT_EQ(entries[0].where, "tracks.json: objects[0]");
    EXPECT_EQ(a.id, "exit4b");
    EXPECT_EQ(a.label, "Exit 4b");
    EXPECT_EQ(a.kind, "waypoint");
    EXPECT_EQ(a.position, glm::vec3(1.9f, 0.0f, -200.0f));
    EXPECT_EQ(a.colour, glm::vec4(0.2f, 1.0f, 0.4f, 1.0f));
    EXPECT_EQ(a.priority, 2);
    EXPECT_EQ(a.halfExtent, glm::vec3(2.0f, 3.0f, 0.5f));
    EXPECT_EQ(entries[1].update.label, "Car 12 (file)");
    EXPECT_FALSE(entries[1].update.position.has_value());
    EXPECT_EQ(entries[2].update.node, "van white");
    EXPECT_TRUE(parseTracksFile(R"({"objects": []})", "t.json").empty());
}

TEST(TracksFile, EveryBadFieldHasItsMessage) {
    struct Case {
        const char* text;
        const char* error;
    } cases[] = {
        {"{ not json", "tracks.json: not valid JSON at line 1, column 3: expected a member name in "
                       "double quotes, found the word 'not'"},
        {"[]", "tracks.json: expected an object {\"objects\": [...]}"},
        {"{}", "tracks.json: objects: expected an array of tracked objects"},
        {R"({"objects": {}})", "tracks.json: objects: expected an array of tracked objects"},
        {R"({"objects": [], "extra": 1})", "tracks.json: extra: unknown field (known: objects)"},
        {R"({"objects": [7]})", "tracks.json: objects[0]: expected an object with an id"},
        {R"({"objects": [{"label": "x"}]})", "tracks.json: objects[0].id: missing"},
        {R"({"objects": [{"id": "a", "position": [0,0,0]}, {"id": ""}]})",
         "tracks.json: objects[1].id: expected a non-empty string"},
        {R"({"objects": [{"id": "a", "position": [0,0,0]}, {"id": "a", "position": [1,1,1]}]})",
         "tracks.json: objects[1].id: 'a' is already used by objects[0]"},
        {R"({"objects": [{"id": "a"}, {"id": "b"}, {"id": "c"}, {"id": "d", "position": [1, 2]}]})",
         "tracks.json: objects[3].position: expected an array of 3 finite numbers"},
        {R"({"objects": [{"id": "a", "position": [1e39, 2, 3]}]})",
         "tracks.json: objects[0].position: expected an array of 3 finite numbers"},
        {R"({"objects": [{"id": "a", "label": ["x"]}]})",
         "tracks.json: objects[0].label: expected a string"},
        {R"({"objects": [{"id": "a", "kind": 3}]})",
         "tracks.json: objects[0].kind: expected a non-empty string"},
        {R"({"objects": [{"id": "a", "priority": 0.5}]})",
         "tracks.json: objects[0].priority: expected an integer"},
        {R"({"objects": [{"id": "a", "colour": [1, 0, 0, 1, 1]}]})",
         "tracks.json: objects[0].colour: expected an array of 3 or 4 finite numbers"},
        {R"({"objects": [{"id": "a", "halfExtent": [1, 1]}]})",
         "tracks.json: objects[0].halfExtent: expected an array of 3 finite numbers >= 0"},
        {R"({"objects": [{"id": "a", "node": ""}]})",
         "tracks.json: objects[0].node: expected the non-empty name of a scene node"},
        {R"({"objects": [{"id": "a", "node": "n", "position": [0, 0, 0]}]})",
         "tracks.json: objects[0].node: give a position or a node, not both"},
        {R"({"objects": [{"id": "a", "remove": true}]})",
         "tracks.json: objects[0].remove: unknown field"},
    };
    for (const Case& c : cases) {
        std::string e = errorOf(c.text);
        EXPECT_EQ(e.rfind(c.error, 0), 0u) << c.text << "\n -> " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
}

TEST(TracksFile, MissingFileNamesIt) {
    try {
        loadTracksFile("/nonexistent/tracks.json");
        FAIL() << "no error";
    } catch (const BadInputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/tracks.json: ", 0), 0u) << e.what();
    }
}

} // namespace
} // namespace cliphud
