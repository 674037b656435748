#pragma once
// A client of the Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1): connects
// to ws://HOST:PORT, subscribes to the channels that carry foxglove.SceneUpdate in JSON (all
// of them, or the one whose topic the feed spec names) and hands each message's JSON text to
// the handler, on the client's own thread. Internal to the feed reader (feed_reader.h).
//
// The transport is websocketpp (Debian's libwebsocketpp-dev, on standalone Asio); what the
// protocol's messages mean is FoxgloveSession's (foxglove_session.h), so this file only moves
// bytes, reconnects and logs. Messages over kMaxFoxgloveMessageBytes end the connection (the
// next attempt follows a second later).

#include "app/tracking/feed_spec.h"

#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace cliphud {

class FoxgloveClient {
public:
    using Handler = std::function<void(std::string_view json)>;
    // Starts connecting; never blocks. Problems (no server, a closed connection) are logged
    // once, rate-limited, and the client tries again every second.
    FoxgloveClient(const FeedSpec& spec, Handler onMessage);
    ~FoxgloveClient(); // stops the thread promptly and closes the connection
    FoxgloveClient(const FoxgloveClient&) = delete;
    FoxgloveClient& operator=(const FoxgloveClient&) = delete;

private:
    struct Impl;
    std::unique_ptr<Impl> mImpl;
};

} // namespace cliphud
