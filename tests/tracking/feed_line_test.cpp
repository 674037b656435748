// parseFeedLine: every kind of line a simulator (or garbage) can send.

#include "app/tracking/feed_line.h"

#include <gtest/gtest.h>

#include <string>

namespace cliphud {
namespace {

TEST(FeedLine, CreateWithEveryField) {
    FeedLine l = parseFeedLine(R"({"id": "car7", "label": "Car 7", "kind": "vehicle",
        "priority": 3, "colour": [1, 0.5, 0], "position": [1.5, 0, -40],
        "halfExtent": [0.9, 0.7, 2.2]})");
    ASSERT_EQ(l.kind, FeedLine::Kind::Update) << l.error;
    const TrackUpdate& u = l.updates.at(0);
    EXPECT_EQ(u.id, "car7");
    EXPECT_FALSE(u.remove);
    EXPECT_EQ(u.label, "Car 7");
    EXPECT_EQ(u.kind, "vehicle");
    EXPECT_EQ(u.priority, 3);
    EXPECT_EQ(u.colour, glm::vec4(1.0f, 0.5f, 0.0f, 1.0f));
    EXPECT_EQ(u.position, glm::vec3(1.5f, 0.0f, -40.0f));
    EXPECT_EQ(u.halfExtent, glm::vec3(0.9f, 0.7f, 2.2f));
    EXPECT_FALSE(u.node.has_value());
}

TEST(FeedLine, PartialUpdateSetsOnlyWhatItNames) {
    FeedLine l = parseFeedLine(R"({"id": "car7", "position": [1, 2, 3]})");
    ASSERT_EQ(l.kind, FeedLine::Kind::Update) << l.error;
    EXPECT_EQ(l.updates.at(0).position, glm::vec3(1, 2, 3));
    EXPECT_FALSE(l.updates.at(0).label || l.updates.at(0).kind || l.updates.at(0).priority ||
                 l.updates.at(0).colour || l.updates.at(0).halfExtent || l.updates.at(0).node);
    FeedLine colour = parseFeedLine(R"({"id": "x", "colour": [0.1, 0.2, 0.3, 0.4]})");
    ASSERT_EQ(colour.kind, FeedLine::Kind::Update) << colour.error;
    EXPECT_EQ(colour.updates.at(0).colour, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    FeedLine node = parseFeedLine(R"({"id": "x", "node": "van white", "priority": 2.0})");
    ASSERT_EQ(node.kind, FeedLine::Kind::Update) << node.error;
    EXPECT_EQ(node.updates.at(0).node, "van white");
    EXPECT_EQ(node.updates.at(0).priority, 2);
}

TEST(FeedLine, Remove) {
    FeedLine l = parseFeedLine(R"({"id": "car7", "remove": true})");
    ASSERT_EQ(l.kind, FeedLine::Kind::Update) << l.error;
    EXPECT_TRUE(l.updates.at(0).remove);
    EXPECT_EQ(l.updates.at(0).id, "car7");
    FeedLine notRemoved = parseFeedLine(R"({"id": "car7", "remove": false, "label": "x"})");
    ASSERT_EQ(notRemoved.kind, FeedLine::Kind::Update) << notRemoved.error;
    EXPECT_FALSE(notRemoved.updates.at(0).remove);
    EXPECT_EQ(notRemoved.updates.at(0).label, "x");
}

TEST(FeedLine, BlankLinesAreSkippedNotErrors) {
    for (const char* line : {"", "   ", "\t\r", "\r"}) {
        EXPECT_EQ(parseFeedLine(line).kind, FeedLine::Kind::Blank) << '"' << line << '"';
    }
    FeedLine crlf = parseFeedLine("{\"id\": \"a\", \"position\": [0, 0, 0]}\r");
    EXPECT_EQ(crlf.kind, FeedLine::Kind::Update) << crlf.error;
}

TEST(FeedLine, ErrorsNameTheFieldAndTheProblem) {
    struct Case {
        const char* line;
        const char* error;
    } cases[] = {
        {"{\"id\": ", "not valid JSON at column 8: the line ends before the JSON is complete"},
        {"garbage", "not valid JSON at column 1: expected a value"},
        // A UTF-8 sequence cut off by the end of the line (found by fuzz_feed_line).
        {"\"#ar7\xe8", "not valid JSON at column 7: the line ends inside a UTF-8 sequence"},
        {"{\"id\": \"a\xe8", "not valid JSON at column 11: the line ends inside a UTF-8 sequence"},
        {"{\"id\": \"a\"} trailing",
         "not valid JSON at column 13: more text after the end of the JSON value"},
        {"[1, 2, 3]", "expected a JSON object with an id"},
        {"42", "expected a JSON object with an id"},
        {"{}", "id: missing"},
        {R"({"position": [0, 0, 0]})", "id: missing"},
        {R"({"id": ""})", "id: expected a non-empty string"},
        {R"({"id": 7})", "id: expected a non-empty string"},
        {R"({"id": "a", "position": [1, 2]})", "position: expected an array of 3 finite numbers"},
        {R"({"id": "a", "position": [1, 2, 3, 4]})",
         "position: expected an array of 3 finite numbers"},
        {R"({"id": "a", "position": "1 2 3"})", "position: expected an array of 3 finite"},
        {R"({"id": "a", "position": [1, "2", 3]})", "position: expected an array of 3 finite"},
        {R"({"id": "a", "position": [1, null, 3]})", "position: expected an array of 3 finite"},
        {R"({"id": "a", "position": [1e39, 0, 0]})", "position: expected an array of 3 finite"},
        {R"({"id": "a", "position": [-1e300, 0, 0]})", "position: expected an array of 3 finite"},
        {R"({"id": "a", "position": [1e400, 0, 0]})",
         "not valid JSON at column 26: the number 1e400 is too large"},
        {R"({"id": "a", "position": [NaN, 0, 0]})",
         "not valid JSON at column 26: expected a value (an object, array, string, number, true, "
         "false or null), found the word 'NaN'"},
        {R"({"id": "a", "position": [Infinity, 0, 0]})", "not valid JSON at column 26: "},
        {R"({"id": "a", "halfExtent": [1, -1, 1]})",
         "halfExtent: expected an array of 3 finite numbers >= 0"},
        {R"({"id": "a", "colour": [1, 1]})", "colour: expected an array of 3 or 4 finite"},
        {R"({"id": "a", "colour": "red"})", "colour: expected an array of 3 or 4 finite"},
        {R"({"id": "a", "label": 12})", "label: expected a string"},
        {R"({"id": "a", "kind": ""})", "kind: expected a non-empty string"},
        {R"({"id": "a", "priority": 2.5})", "priority: expected an integer"},
        {R"({"id": "a", "priority": "high"})", "priority: expected an integer"},
        {R"({"id": "a", "priority": 1e12})", "priority: expected an integer"},
        {R"({"id": "a", "remove": "yes"})", "remove: expected true or false"},
        {R"({"id": "a", "remove": true, "label": "x"})", "remove: a removal carries only the id"},
        {R"({"id": "a", "node": "car red", "position": [0, 0, 0]})",
         "node: give a position or a node, not both"},
        {R"({"id": "a", "node": 3})", "node: expected the non-empty name of a scene node"},
        {R"({"id": "a", "postion": [0, 0, 0]})", "postion: unknown field"},
        {R"({"id": "a", "pos\nition": [0, 0, 0]})", "pos\\x0aition: unknown field"},
    };
    for (const Case& c : cases) {
        FeedLine l = parseFeedLine(c.line);
        EXPECT_EQ(l.kind, FeedLine::Kind::Error) << c.line;
        EXPECT_EQ(l.error.rfind(c.error, 0), 0u) << c.line << " -> " << l.error;
        EXPECT_EQ(l.error.find('\n'), std::string::npos) << l.error;
    }
}

TEST(FeedLine, HugeLinesAreRefusedBeforeParsing) {
    std::string label(kMaxFeedLineBytes, 'x');
    std::string line = "{\"id\": \"a\", \"label\": \"" + label + "\"}";
    FeedLine l = parseFeedLine(line);
    EXPECT_EQ(l.kind, FeedLine::Kind::Error);
    EXPECT_EQ(l.error.rfind("line too long", 0), 0u) << l.error;
    // Deep nesting within the limit is an error, not a crash.
    std::string deep(20000, '[');
    EXPECT_EQ(parseFeedLine(deep).kind, FeedLine::Kind::Error);
    std::string longLabel = "{\"id\": \"a\", \"label\": \"" + std::string(2000, 'y') + "\"}";
    EXPECT_EQ(parseFeedLine(longLabel).error.rfind("label: expected a string of at most", 0), 0u);
}

} // namespace
} // namespace cliphud
