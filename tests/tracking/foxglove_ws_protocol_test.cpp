// The Foxglove WebSocket protocol without a socket: the server's text and binary messages
// parsed (ws_protocol.h), and one connection's subscriptions (foxglove_session.h): which
// channels are subscribed, what advertise/unadvertise change, which payloads are handed on.

#include "app/tracking/foxglove/foxglove_session.h"
#include "app/tracking/foxglove/ws_protocol.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace cliphud {
namespace {

using nlohmann::json;

std::string messageData(std::uint32_t subscription, std::uint64_t ns, const std::string& body) {
    std::string out(1, '\x01');
    for (int i = 0; i < 4; ++i) {
        out += char((subscription >> (8 * i)) & 0xff);
    }
    for (int i = 0; i < 8; ++i) {
        out += char((ns >> (8 * i)) & 0xff);
    }
    return out + body;
}

json channel(std::uint32_t id, const std::string& topic, const std::string& encoding = "json",
             const std::string& schema = "foxglove.SceneUpdate") {
    return {{"id", id},
            {"topic", topic},
            {"encoding", encoding},
            {"schemaName", schema},
            {"schema", "{}"},
            {"schemaEncoding", "jsonschema"}};
}

std::string advertise(json channels) {
    return json{{"op", "advertise"}, {"channels", std::move(channels)}}.dump();
}

TEST(FoxgloveWsProtocol, ServerTextMessages) {
    FoxgloveServerText m;
    ASSERT_EQ(parseFoxgloveServerText(R"({"op": "serverInfo", "name": "bridge",
        "capabilities": ["time"], "supportedEncodings": [], "metadata": {}})",
                                      m),
              "");
    EXPECT_EQ(m.op, FoxgloveServerText::Op::ServerInfo);
    EXPECT_EQ(m.name, "bridge");

    ASSERT_EQ(
        parseFoxgloveServerText(advertise({channel(3, "/scene"), channel(9, "/x", "cdr")}), m), "");
    EXPECT_EQ(m.op, FoxgloveServerText::Op::Advertise);
    ASSERT_EQ(m.channels.size(), 2u);
    EXPECT_EQ(m.channels[0].id, 3u);
    EXPECT_EQ(m.channels[0].topic, "/scene");
    EXPECT_EQ(m.channels[1].encoding, "cdr");
    EXPECT_EQ(m.channels[1].schemaName, "foxglove.SceneUpdate");

    ASSERT_EQ(parseFoxgloveServerText(R"({"op": "unadvertise", "channelIds": [3, 4294967295]})", m),
              "");
    EXPECT_EQ(m.op, FoxgloveServerText::Op::Unadvertise);
    EXPECT_EQ(m.channelIds, (std::vector<std::uint32_t>{3, 4294967295u}));

    ASSERT_EQ(parseFoxgloveServerText(R"({"op": "status", "level": 2, "message": "a\nb"})", m), "");
    EXPECT_EQ(m.op, FoxgloveServerText::Op::Status);
    EXPECT_EQ(m.level, 2);
    EXPECT_EQ(m.message.find('\n'), std::string::npos) << "status text is made one line";

    ASSERT_EQ(parseFoxgloveServerText(R"({"op": "advertiseServices", "services": []})", m), "");
    EXPECT_EQ(m.op, FoxgloveServerText::Op::Other);
    EXPECT_EQ(m.name, "advertiseServices");
}

TEST(FoxgloveWsProtocol, BadServerTextIsOneLineNamingTheField) {
    const std::pair<std::string, std::string> cases[] = {
        {"[1]", "expected a JSON object with an \"op\""},
        {R"({"name": "x"})", "expected a JSON object with an \"op\""},
        {R"({"op": "serverInfo"})", "serverInfo: name: expected a string of at most 4096 bytes"},
        {advertise({channel(1, "/a"), json{{"id", -1}, {"topic", "/b"}}}),
         "advertise: channels[1].id: expected an integer 0..4294967295"},
        {advertise({json{{"id", 2}, {"topic", "/b"}, {"encoding", "json"}}}),
         "advertise: channels[0].schemaName: expected a string of at most 4096 bytes"},
        {advertise({json{{"id", 2.5}}}),
         "advertise: channels[0].id: expected an integer 0..4294967295"},
        {R"({"op": "advertise", "channels": {}})",
         "advertise: channels: expected an array of at most 10000 channels"},
        {R"({"op": "unadvertise", "channelIds": [1, "2"]})",
         "unadvertise: channelIds: expected an array of at most 10000 integers 0..4294967295"},
        {R"({"op": "status", "level": 7, "message": ""})",
         "status: level: expected 0 (info), 1 (warning) or 2 (error)"},
    };
    for (const auto& [text, error] : cases) {
        FoxgloveServerText m;
        EXPECT_EQ(parseFoxgloveServerText(text, m), error) << text;
    }
    FoxgloveServerText m;
    std::string error = parseFoxgloveServerText("{\"op\": ", m);
    EXPECT_EQ(error.rfind("not valid JSON", 0), 0u) << error;
}

TEST(FoxgloveWsProtocol, BinaryMessageData) {
    FoxgloveServerBinary b;
    const std::string frame = messageData(0x04030201u, 0x1122334455667788ull, "{\"entities\": []}");
    ASSERT_EQ(parseFoxgloveServerBinary(frame, b), "");
    EXPECT_EQ(b.op, FoxgloveServerBinary::Op::MessageData);
    EXPECT_EQ(b.subscriptionId, 0x04030201u);
    EXPECT_EQ(b.timestampNs, 0x1122334455667788ull);
    EXPECT_EQ(b.payload, "{\"entities\": []}");

    ASSERT_EQ(parseFoxgloveServerBinary(messageData(1, 2, ""), b), "");
    EXPECT_EQ(b.payload, "");
    EXPECT_EQ(parseFoxgloveServerBinary(frame.substr(0, 12), b),
              "message data: 12 bytes, shorter than its 13-byte header (opcode, subscription "
              "id, timestamp)");
    EXPECT_EQ(parseFoxgloveServerBinary("", b), "binary message: empty (expected an opcode byte)");
    ASSERT_EQ(parseFoxgloveServerBinary(std::string("\x02\x01\x02\x03\x04\x05\x06\x07\x08", 9), b),
              "");
    EXPECT_EQ(b.op, FoxgloveServerBinary::Op::Other);
    EXPECT_EQ(b.opcode, 2);
}

TEST(FoxgloveWsProtocol, ClientRequests) {
    EXPECT_EQ(json::parse(foxgloveSubscribe({{1, 3}, {2, 7}})),
              json::parse(R"({"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 3},
                              {"id": 2, "channelId": 7}]})"));
    EXPECT_EQ(json::parse(foxgloveUnsubscribe({4})),
              json::parse(R"({"op": "unsubscribe", "subscriptionIds": [4]})"));
}

TEST(FoxgloveSession, SubscribesToSceneUpdateJsonChannelsOfTheTopic) {
    FoxgloveSession session("/scene");
    FoxgloveSession::Reply r = session.onText(advertise({
        channel(1, "/scene"), channel(2, "/scene", "protobuf"), // noted, not read
        channel(3, "/other"),                                   // another topic
        channel(4, "/scene", "json", "foxglove.LaserScan")      // another schema
    }));
    ASSERT_EQ(r.error, "");
    ASSERT_EQ(r.send.size(), 1u);
    EXPECT_EQ(json::parse(r.send[0]), json::parse(foxgloveSubscribe({{1, 1}})));
    ASSERT_EQ(r.notes.size(), 2u);
    EXPECT_EQ(r.notes[0], "subscribed to /scene (channel 1)");
    EXPECT_EQ(r.notes[1], "topic /scene carries foxglove.SceneUpdate in 'protobuf': only "
                          "foxglove.SceneUpdate in json is read, not subscribed");
    // What ROS 2's foxglove_bridge advertises is named too.
    r = session.onText(advertise({channel(5, "/scene", "cdr", "foxglove_msgs/msg/SceneUpdate")}));
    EXPECT_TRUE(r.send.empty());
    ASSERT_EQ(r.notes.size(), 0u) << "one note per topic";
    FoxgloveSession ros("/ros_scene");
    r = ros.onText(advertise({channel(5, "/ros_scene", "cdr", "foxglove_msgs/msg/SceneUpdate")}));
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_EQ(r.notes[0], "topic /ros_scene carries foxglove_msgs/msg/SceneUpdate in 'cdr': only "
                          "foxglove.SceneUpdate in json is read, not subscribed");
    EXPECT_EQ(session.subscriptions(), 1u);

    std::string_view payload;
    std::string error;
    const std::string frame = messageData(1, 5, "{\"entities\": []}"); // payload views it
    EXPECT_TRUE(session.onBinary(frame, payload, error));
    EXPECT_EQ(payload, "{\"entities\": []}");
    EXPECT_FALSE(session.onBinary(messageData(2, 5, "{}"), payload, error)) << "not ours";
    EXPECT_EQ(error, "");
    EXPECT_FALSE(session.onBinary("\x01\x01", payload, error));
    EXPECT_NE(error, "");

    // Advertised again as it was: nothing to do.
    r = session.onText(advertise({channel(1, "/scene")}));
    EXPECT_TRUE(r.send.empty());
    // Gone, then back under a new id: subscribed again with a fresh subscription id.
    r = session.onText(R"({"op": "unadvertise", "channelIds": [1, 3]})");
    EXPECT_EQ(session.subscriptions(), 0u);
    EXPECT_FALSE(session.onBinary(messageData(1, 5, "{}"), payload, error));
    r = session.onText(advertise({channel(8, "scene")})); // topics match without their '/'
    ASSERT_EQ(r.send.size(), 1u);
    EXPECT_EQ(json::parse(r.send[0]), json::parse(foxgloveSubscribe({{2, 8}})));
    EXPECT_TRUE(session.onBinary(messageData(2, 5, "{}"), payload, error));
    // The same id advertised as something else is unsubscribed.
    r = session.onText(advertise({channel(8, "scene", "cdr")}));
    ASSERT_EQ(r.send.size(), 1u);
    EXPECT_EQ(json::parse(r.send[0]), json::parse(foxgloveUnsubscribe({2})));
    EXPECT_EQ(session.subscriptions(), 0u);
}

TEST(FoxgloveSession, WithoutATopicEverySceneUpdateChannelAndResetForgetsAll) {
    FoxgloveSession session("");
    FoxgloveSession::Reply r =
        session.onText(advertise({channel(1, "/a"), channel(2, "/b"), channel(3, "/c", "cdr")}));
    ASSERT_EQ(r.send.size(), 1u);
    EXPECT_EQ(json::parse(r.send[0]), json::parse(foxgloveSubscribe({{1, 1}, {2, 2}})));
    session.reset();
    EXPECT_EQ(session.subscriptions(), 0u);
    r = session.onText(R"({"op": "status", "level": 1, "message": "slow"})");
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_EQ(r.notes[0], "server warning: slow");
    r = session.onText("{\"op\": \"advertise\", \"channels\": 3}");
    EXPECT_NE(r.error, "");
    EXPECT_TRUE(r.send.empty());
}

} // namespace
} // namespace cliphud
