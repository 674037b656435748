// Fuzz target: a stream of UDP datagrams for an OSI feed, through OsiDatagrams (whole messages
// and esmini's chunks) and OsiDecoder, as FeedReader uses them. The input is a sequence of
// datagrams, each after a 2-byte little-endian length (a short last one takes what is left).
// Errors are one line; the reassembly never holds more than one message's limit.

#include "app/tracking/osi/osi_message.h"
#include "tests/fuzz/fuzz_check.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cliphud::OsiDatagrams datagrams;
    cliphud::OsiDecoder decoder;
    std::string message, error;
    std::size_t at = 0;
    while (at < size) {
        std::size_t n = data[at];
        if (at + 1 < size) {
            n |= std::size_t(data[at + 1]) << 8;
        }
        at += 2;
        const std::size_t take = at < size ? std::min(n, size - at) : 0;
        std::string_view datagram(reinterpret_cast<const char*>(data) + std::min(at, size), take);
        at += take;
        if (!datagrams.add(datagram, message, error)) {
            if (!error.empty()) {
                cliphud::fuzz::requireOneLine(error);
            }
            continue;
        }
        std::vector<cliphud::TrackUpdate> out;
        std::string decodeError = decoder.decode(message, out);
        if (!decodeError.empty()) {
            cliphud::fuzz::requireOneLine(decodeError);
        }
    }
    return 0;
}
