// foxglove.SceneUpdate JSON into tracked-object updates: entity to object (id, box, pose,
// label, kind, colour, time, lifetime), Foxglove's axes onto the scene's, deletions, what an
// entity without a box is placed by, and one line naming the first bad field.

#include "app/tracking/feed_line.h"
#include "app/tracking/foxglove/scene_update.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace cliphud {
namespace {

using nlohmann::json;

json carEntity() {
    return json::parse(R"({
        "timestamp": {"sec": 1700000000, "nsec": 250000000}, "frame_id": "map", "id": "car",
        "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": false,
        "metadata": [{"key": "kind", "value": "vehicle"}, {"key": "label", "value": "ignored"}],
        "cubes": [{"pose": {"position": {"x": 30, "y": -2, "z": 0.75},
                            "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}},
                   "size": {"x": 4.5, "y": 1.8, "z": 1.5}, "color": {"r": 1, "g": 0.3, "b": 0.2, "a": 0.5}},
                  {"pose": {"position": {"x": 0, "y": 0, "z": 0}}, "size": {"x": 1, "y": 1, "z": 1}}],
        "texts": [{"pose": {"position": {"x": 30, "y": -2, "z": 2.2}}, "text": "Car 1", "font_size": 12}],
        "arrows": [], "spheres": [], "cylinders": [], "lines": [], "triangles": [], "models": []
    })");
}

std::vector<TrackUpdate> read(const json& message) {
    std::vector<TrackUpdate> out;
    std::string error = readSceneUpdate(message, out);
    EXPECT_EQ(error, "") << message.dump();
    return out;
}

std::string errorOf(const json& message) {
    std::vector<TrackUpdate> out;
    std::string error = readSceneUpdate(message, out);
    EXPECT_TRUE(out.empty()) << "a refused message must add nothing: " << error;
    return error;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(FoxgloveSceneUpdate, EntityBecomesOneObjectInSceneAxes) {
    std::vector<TrackUpdate> out = read({{"entities", {carEntity()}}});
    ASSERT_EQ(out.size(), 1u);
    const TrackUpdate& u = out[0];
    EXPECT_EQ(u.id, "fox:car");
    EXPECT_FALSE(u.remove);
    // x forward -> -Z, y left -> -X, z up -> +Y: 30 m ahead, 2 m to the right, 0.75 m up.
    ASSERT_TRUE(u.position);
    expectNear(*u.position, glm::vec3(2.0f, 0.75f, -30.0f));
    // The car's length (Foxglove x) lies along the scene's z, its width along x.
    ASSERT_TRUE(u.halfExtent);
    expectNear(*u.halfExtent, glm::vec3(0.9f, 0.75f, 2.25f));
    ASSERT_TRUE(u.orientation);
    EXPECT_NEAR(std::fabs(glm::dot(*u.orientation, glm::quat(1, 0, 0, 0))), 1.0f, 1e-6f);
    EXPECT_EQ(u.label.value_or("?"), "Car 1"); // the text wins over metadata "label"
    EXPECT_EQ(u.kind.value_or("?"), "vehicle");
    ASSERT_TRUE(u.colour);
    EXPECT_NEAR(u.colour->g, 0.3f, 1e-6f);
    EXPECT_NEAR(u.colour->a, 0.5f, 1e-6f);
    ASSERT_TRUE(u.time);
    EXPECT_NEAR(*u.time, 1700000000.25, 1e-6);
    EXPECT_FALSE(u.lifetime) << "a zero lifetime means forever";
}

TEST(FoxgloveSceneUpdate, HeadingTurnsAboutTheSceneUp) {
    // A car turned 90 degrees left about Foxglove's z faces Foxglove's +y, which is scene -X.
    json e = carEntity();
    const double h = std::sqrt(0.5);
    e["cubes"][0]["pose"]["orientation"] = {{"x", 0}, {"y", 0}, {"z", h}, {"w", h}};
    std::vector<TrackUpdate> out = read({{"entities", {e}}});
    ASSERT_EQ(out.size(), 1u);
    ASSERT_TRUE(out[0].orientation);
    const glm::quat q = *out[0].orientation;
    // The car's own forward (scene -Z in object space) now points along scene -X.
    expectNear(q * glm::vec3(0, 0, -1), glm::vec3(-1, 0, 0));
    expectNear(q * glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
    // The box keeps its own axes: the half extent is the same as unturned.
    expectNear(*out[0].halfExtent, glm::vec3(0.9f, 0.75f, 2.25f));
}

TEST(FoxgloveSceneUpdate, AGivenMappingReplacesTheDefault) {
    // Identity: Foxglove axes are the scene's (a sender that already speaks glTF axes).
    std::vector<TrackUpdate> out;
    ASSERT_EQ(readSceneUpdate({{"entities", {carEntity()}}}, out, glm::mat3(1.0f)), "");
    ASSERT_EQ(out.size(), 1u);
    expectNear(*out[0].position, glm::vec3(30.0f, -2.0f, 0.75f));
    expectNear(*out[0].halfExtent, glm::vec3(2.25f, 0.9f, 0.75f));
}

TEST(FoxgloveSceneUpdate, TimestampsAndLifetimes) {
    json e = carEntity();
    e["timestamp"] = {{"sec", 0}, {"nsec", 0}};
    e["lifetime"] = {{"sec", 1}, {"nsec", 500000000}};
    std::vector<TrackUpdate> out = read({{"entities", {e}}});
    ASSERT_EQ(out.size(), 1u);
    EXPECT_FALSE(out[0].time) << "a zero stamp is no time";
    ASSERT_TRUE(out[0].lifetime);
    EXPECT_NEAR(*out[0].lifetime, 1.5, 1e-9);
    e.erase("timestamp");
    e["timestamp"] = {{"sec", 12.0}, {"nsec", 5}}; // 12.0 is an integer in JSON's eyes
    out = read({{"entities", {e}}});
    ASSERT_TRUE(out[0].time);
    EXPECT_NEAR(*out[0].time, 12.000000005, 1e-12);
}

TEST(FoxgloveSceneUpdate, DeletionsComeFirstAndAllRemovesEveryFoxgloveObject) {
    json message = {{"deletions",
                     {{{"timestamp", {{"sec", 5}, {"nsec", 0}}}, {"type", 0}, {"id", "car"}},
                      {{"timestamp", {{"sec", 5}, {"nsec", 0}}}, {"type", 1}, {"id", ""}},
                      {{"type", 0}, {"id", "sign"}}}},
                    {"entities", {carEntity()}}};
    std::vector<TrackUpdate> out = read(message);
    ASSERT_EQ(out.size(), 4u);
    EXPECT_EQ(out[0].id, "fox:car");
    EXPECT_TRUE(out[0].remove);
    EXPECT_FALSE(out[0].removeAll);
    EXPECT_FALSE(out[0].position);
    EXPECT_EQ(out[1].id, "fox:");
    EXPECT_TRUE(out[1].remove && out[1].removeAll);
    EXPECT_EQ(out[2].id, "fox:sign");
    EXPECT_TRUE(out[2].remove);
    // The re-added car follows its own deletion, as Foxglove applies deletions first.
    EXPECT_EQ(out[3].id, "fox:car");
    EXPECT_FALSE(out[3].remove);
}

TEST(FoxgloveSceneUpdate, WhatPlacesAnEntityWithoutACube) {
    // An arrow: the box is centred halfway along shaft and head, which point along its x.
    json arrow = {{"id", "a"},
                  {"arrows",
                   {{{"pose", {{"position", {{"x", 10}, {"y", 0}, {"z", 0}}}}},
                     {"shaft_length", 3},
                     {"shaft_diameter", 0.2},
                     {"head_length", 1},
                     {"head_diameter", 0.5}}}}};
    // A sphere is boxed by its size; a text alone is a point named by it.
    json sphere = {{"id", "s"},
                   {"spheres",
                    {{{"pose", {{"position", {{"x", 5}, {"y", 1}, {"z", 0}}}}},
                      {"size", {{"x", 2}, {"y", 2}, {"z", 2}}}}}}};
    json text = {
        {"id", "t"},
        {"texts", {{{"pose", {{"position", {{"x", 7}, {"y", 0}, {"z", 3}}}}}, {"text", "Gate"}}}}};
    json lines = {{"id", "l"}, {"lines", {{{"points", json::array()}}}}};
    json named = {{"id", "m"},
                  {"models", {{{"pose", {{"position", {{"x", 1}, {"y", 0}, {"z", 0}}}}}}}},
                  {"metadata", {{{"key", "name"}, {"value", "Tree"}}}}};
    std::vector<TrackUpdate> out = read({{"entities", {arrow, sphere, text, lines, named}}});
    ASSERT_EQ(out.size(), 4u) << "an entity of lines only has no place and is skipped";
    expectNear(*out[0].position, glm::vec3(0, 0, -12));
    expectNear(*out[0].halfExtent, glm::vec3(0.25f, 0.25f, 2.0f));
    expectNear(*out[1].position, glm::vec3(-1, 0, -5));
    expectNear(*out[1].halfExtent, glm::vec3(1, 1, 1));
    expectNear(*out[2].position, glm::vec3(0, 3, -7));
    EXPECT_FALSE(out[2].halfExtent);
    EXPECT_EQ(out[2].label.value_or("?"), "Gate");
    EXPECT_EQ(out[3].id, "fox:m");
    EXPECT_EQ(out[3].label.value_or("?"), "Tree");
}

TEST(FoxgloveSceneUpdate, MissingPoseFieldsAreTheIdentityAndMissingAlphaIsOpaque) {
    json e = {{"id", ""}, {"cubes", {{{"color", {{"r", 0.5}, {"g", 0.5}, {"b", 0.5}}}}}}};
    std::vector<TrackUpdate> out = read({{"entities", {e}}});
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, "fox:");
    expectNear(*out[0].position, glm::vec3(0));
    expectNear(*out[0].halfExtent, glm::vec3(0));
    EXPECT_NEAR(out[0].colour->a, 1.0f, 1e-6f);
}

TEST(FoxgloveSceneUpdate, BadFieldsAreOneLineNamingTheField) {
    struct Case {
        json message;
        std::string error;
    };
    auto with = [](const char* pointer, json value) {
        json m = {{"entities", {carEntity(), carEntity(), carEntity(), carEntity()}}};
        m[json::json_pointer(std::string("/entities/3") + pointer)] = value;
        return m;
    };
    const Case cases[] = {
        {with("/cubes/0/size", {{"x", -1}, {"y", 1}, {"z", 1}}),
         "entities[3].cubes[0].size: expected {x, y, z} of finite numbers >= 0 (at most 1e5)"},
        {with("/cubes/0/size", {{"x", 1e6}, {"y", 1}, {"z", 1}}),
         "entities[3].cubes[0].size: expected {x, y, z} of finite numbers >= 0 (at most 1e5)"},
        {with("/cubes/1/pose/position/y", "1"),
         "entities[3].cubes[1].pose.position: expected {x, y, z} of finite numbers"},
        {with("/cubes/0/pose/orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 0}}),
         "entities[3].cubes[0].pose.orientation: expected {x, y, z, w} of finite numbers, not "
         "all 0"},
        {with("/cubes/0/color/r", 1.5),
         "entities[3].cubes[0].color: expected {r, g, b, a} of numbers from 0 to 1"},
        {with("/cubes/0/pose", json::array()),
         "entities[3].cubes[0].pose: expected {position, orientation}"},
        {with("/cubes", json::object()), "entities[3].cubes: expected an array"},
        {with("/cubes/0", 7), "entities[3].cubes[0]: expected an object"},
        {with("/timestamp/nsec", 1000000000),
         "entities[3].timestamp: expected {sec, nsec}: integers, sec >= 0 and 0 <= nsec <= "
         "999999999"},
        {with("/lifetime/sec", 1.5),
         "entities[3].lifetime: expected {sec, nsec}: integers, sec >= 0 and 0 <= nsec <= "
         "999999999"},
        {with("/id", 12), "entities[3].id: expected a string of at most 1024 bytes"},
        {with("/texts/0/text", json::array()),
         "entities[3].texts[0].text: expected a string of at most 1024 bytes"},
        {with("/metadata/1", {{"key", "k"}}),
         "entities[3].metadata[1]: expected {key, value}: strings of at most 1024 bytes each"},
        {with("/frame_locked", 1), "entities[3].frame_locked: expected true or false"},
        {with("/lines", 1), "entities[3].lines: expected an array"},
        {json{{"entities", {1}}}, "entities[0]: expected an object"},
        {json{{"entities", 1}}, "entities: expected an array of at most 10000 entities"},
        {json{{"deletions", {{{"type", 2}}}}},
         "deletions[0].type: expected 0 (MATCHING_ID) or 1 (ALL)"},
        {json{{"deletions", {{{"type", 0}, {"id", false}}}}},
         "deletions[0].id: expected a string of at most 1024 bytes"},
        {json{{"deletions", {{{"type", 0}, {"timestamp", 3}}}}},
         "deletions[0].timestamp: expected {sec, nsec}: integers, sec >= 0 and 0 <= nsec <= "
         "999999999"},
        {json::array(), "expected a foxglove.SceneUpdate object {entities, deletions}"},
    };
    for (const Case& c : cases) {
        EXPECT_EQ(errorOf(c.message), c.error);
    }
}

TEST(FoxgloveSceneUpdate, CountsAreCapped) {
    json many = json::array();
    for (std::size_t i = 0; i <= kMaxSceneEntities; ++i) {
        many.push_back(json::object());
    }
    EXPECT_EQ(errorOf({{"entities", many}}),
              "entities: expected an array of at most 10000 entities");
    json cubes = json::array();
    for (std::size_t i = 0; i <= kMaxScenePrimitives; ++i) {
        cubes.push_back(json::object());
    }
    EXPECT_EQ(errorOf({{"entities", {{{"cubes", cubes}}}}}),
              "entities[0].cubes: 10001 primitives, at most 10000");
    many.erase(many.size() - 1);
    std::vector<TrackUpdate> out;
    EXPECT_EQ(readSceneUpdate({{"entities", many}}, out), "");
    EXPECT_TRUE(out.empty()) << "entities with nothing to place add nothing";
}

TEST(FoxgloveSceneUpdate, TextForm) {
    std::vector<TrackUpdate> out;
    EXPECT_EQ(readSceneUpdateText("{\n \"entities\": [\n" + carEntity().dump(2) + "\n]}", out), "");
    EXPECT_EQ(out.size(), 1u);
    out.clear();
    std::string error = readSceneUpdateText("{\"entities\": [}", out);
    EXPECT_EQ(error.rfind("not valid JSON", 0), 0u) << error;
    EXPECT_EQ(readSceneUpdateText("[1]", out),
              "expected a foxglove.SceneUpdate object {entities, deletions}");
    EXPECT_EQ(readSceneUpdateText(std::string(kMaxSceneUpdateBytes + 1, ' '), out),
              "message too long (16777217 bytes, at most 16777216)");
}

TEST(FoxgloveSceneUpdate, FeedLinesReadSceneUpdates) {
    FeedLine line =
        parseFeedLine(json{{"entities", {carEntity()}}, {"deletions", json::array()}}.dump());
    ASSERT_EQ(line.kind, FeedLine::Kind::Update) << line.error;
    ASSERT_EQ(line.updates.size(), 1u);
    EXPECT_EQ(line.updates[0].id, "fox:car");
    line = parseFeedLine(R"({"entities": [{"id": "x", "cubes": [{"size": {"x": "big"}}]}]})");
    EXPECT_EQ(line.kind, FeedLine::Kind::Error);
    EXPECT_EQ(line.error,
              "entities[0].cubes[0].size: expected {x, y, z} of finite numbers >= 0 (at most 1e5)");
}

} // namespace
} // namespace cliphud
