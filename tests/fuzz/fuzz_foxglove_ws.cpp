// Fuzz target: what a Foxglove WebSocket server sends, through one connection's session
// (foxglove_session.h, which parses with ws_protocol.h). The first byte picks text or binary
// for each message; messages are separated by a 0xff byte, so one input drives a sequence
// (advertise, then message data, ...). Errors must be one line; nothing may throw.

#include "app/tracking/foxglove/foxglove_session.h"
#include "tests/fuzz/fuzz_check.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view rest(reinterpret_cast<const char*>(data), size);
    cliphud::FoxgloveSession session(size % 2 ? "/scene" : "");
    while (!rest.empty()) {
        std::size_t end = rest.find('\xff');
        std::string_view message = rest.substr(0, end);
        rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
        if (message.empty()) {
            continue;
        }
        const bool binary = message[0] == 'b';
        message.remove_prefix(1);
        if (binary) {
            std::string_view payload;
            std::string error;
            session.onBinary(message, payload, error);
            if (!error.empty()) {
                cliphud::fuzz::requireOneLine(error);
            }
        } else {
            cliphud::FoxgloveSession::Reply reply = session.onText(message);
            if (!reply.error.empty()) {
                cliphud::fuzz::requireOneLine(reply.error);
            }
            for (const std::string& note : reply.notes) {
                cliphud::fuzz::requireOneLine(note);
            }
        }
    }
    return 0;
}
