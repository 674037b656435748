#pragma once
// One connection's state as a subscriber of the Foxglove WebSocket protocol, without the
// socket (foxglove_client.h owns that): which channels the server advertises, which of them we
// subscribed to, and what to do with each message from the server. Tested and fuzzed alone.
//
// Wanted channels carry schemaName "foxglove.SceneUpdate" in encoding "json", on any topic or
// on the one the feed names (matched with or without its leading '/': ws://h:p/scene picks
// "/scene" or "scene"). Each is subscribed as soon as it is advertised, also when advertised
// again later; an unadvertised channel's subscription is forgotten (the server has dropped it).
// A SceneUpdate channel that cannot be read (protobuf; ROS 2's foxglove_bridge sends
// foxglove_msgs/msg/SceneUpdate in cdr) is named once in a note, as the feed would otherwise
// just stay empty.

#include "app/tracking/foxglove/ws_protocol.h"

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace cliphud {

constexpr const char* kSceneUpdateSchema = "foxglove.SceneUpdate";

class FoxgloveSession {
public:
    explicit FoxgloveSession(std::string topic) : mTopic(std::move(topic)) {}

    struct Reply {
        std::vector<std::string> send;  // text messages to send to the server, in order
        std::vector<std::string> notes; // one-line news for the log (subscribed, server status)
        std::string error;              // "" or why the message was skipped
    };
    Reply onText(std::string_view text);
    // True when `bytes` is a message on one of our subscriptions: its payload (the
    // SceneUpdate's JSON text) is then in `payload`. False for other binary messages, for a
    // subscription we do not hold (one just ended) and for bad ones (then `error` is set).
    bool onBinary(std::string_view bytes, std::string_view& payload, std::string& error);

    // A new connection: the server will advertise again.
    void reset();
    std::size_t subscriptions() const { return mChannelOf.size(); }

    static bool wanted(const FoxgloveChannel& channel, const std::string& topic);

private:
    std::string mTopic;
    std::uint32_t mNextSubscription = 1;
    std::map<std::uint32_t, std::uint32_t> mSubscriptionOf; // channel -> subscription
    std::map<std::uint32_t, std::uint32_t> mChannelOf;      // subscription -> channel
    std::set<std::string> mNamedTopics;                     // notes about unreadable channels
};

} // namespace cliphud
