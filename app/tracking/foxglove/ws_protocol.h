#pragma once
// The messages of the Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1, the spec
// of github.com/foxglove/ws-protocol) that a subscribing client reads and writes, parsed and
// written without a socket so they can be tested and fuzzed on their own:
//
//   server, text:   {"op": "serverInfo", "name", ...}   {"op": "status", "level", "message"}
//                   {"op": "advertise", "channels": [{"id", "topic", "encoding", "schemaName",
//                    "schema", ...}]}              {"op": "unadvertise", "channelIds": [...]}
//   server, binary: 0x01 Message Data: u32 subscription id, u64 receive time (ns), payload
//                   (little-endian); other opcodes (0x02 time, ...) are read as Other
//   client, text:   {"op": "subscribe", "subscriptions": [{"id", "channelId"}]}
//                   {"op": "unsubscribe", "subscriptionIds": [...]}
//
// Text ops a subscriber has no use for (parameterValues, advertiseServices, ...) parse as
// Other, so a server with more capabilities still works. Errors are one line naming the field.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cliphud {

constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";
// Any one message from the server, text or binary (an advertise carries every channel's
// schema; a message's payload is a whole SceneUpdate).
constexpr std::size_t kMaxFoxgloveMessageBytes = std::size_t(16) << 20;
constexpr std::size_t kMaxFoxgloveChannels = 10000; // in one advertise or unadvertise

struct FoxgloveChannel {
    std::uint32_t id = 0;
    std::string topic;
    std::string encoding;   // "json", "protobuf", "cdr", ...
    std::string schemaName; // "foxglove.SceneUpdate", ...
};

struct FoxgloveServerText {
    enum class Op { ServerInfo, Status, Advertise, Unadvertise, Other };
    Op op = Op::Other;
    std::string name;                      // ServerInfo: the server's name; Other: the op
    int level = 0;                         // Status: 0 info, 1 warning, 2 error
    std::string message;                   // Status
    std::vector<FoxgloveChannel> channels; // Advertise
    std::vector<std::uint32_t> channelIds; // Unadvertise
};

struct FoxgloveServerBinary {
    enum class Op { MessageData, Other };
    Op op = Op::Other;
    std::uint8_t opcode = 0;
    std::uint32_t subscriptionId = 0; // MessageData
    std::uint64_t timestampNs = 0;    // MessageData: the server's receive time
    std::string_view payload;         // MessageData: a view into the bytes given
};

// Returns "" or one line ("advertise: channels[2].id: expected an integer 0..4294967295").
std::string parseFoxgloveServerText(std::string_view text, FoxgloveServerText& out);
std::string parseFoxgloveServerBinary(std::string_view bytes, FoxgloveServerBinary& out);

// (subscription id, channel id) pairs.
std::string foxgloveSubscribe(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& subs);
std::string foxgloveUnsubscribe(const std::vector<std::uint32_t>& subscriptionIds);

} // namespace cliphud
