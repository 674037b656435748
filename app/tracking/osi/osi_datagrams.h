#pragma once
// OSI over UDP: a datagram is one whole serialised message, or one chunk of a message in
// esmini's framing (OSIReporter.cpp, "Large OSI messages needs to be split"):
//
//   int32 counter    1, 2, 3, ... ; the last chunk's is negated (a one-chunk message: -1)
//   uint32 datasize  bytes of message data that follow (esmini: at most 8192)
//   datasize bytes   the next part of the serialised message
//
// both integers in the sender's byte order (little-endian on every platform esmini runs on).
// A datagram is taken as a chunk when its length is exactly 8 + datasize and 0 < |counter| <=
// kMaxOsiChunks; otherwise it is a whole message. A whole GroundTruth or SensorView cannot
// pass for a chunk by accident: its first byte is a field tag (0x0a, 0x12, ...), which makes
// |counter| far above the limit unless bytes 1-3 are zero, and its bytes 4-7 would also have
// to equal its length minus 8.
//
// Chunks are put together in order, from counter 1 on. A chunk lost or out of order drops the
// message it belongs to (add returns false with one line; the reader rate-limits the warnings)
// and the chunks that follow it until the next counter 1: no waiting, no reordering, at most
// one message (kMaxOsiMessageBytes) buffered. A whole message arriving between chunks replaces
// the unfinished one.

#include <cstddef>
#include <string>
#include <string_view>

namespace cliphud {

constexpr int kMaxOsiChunks = 65536;

class OsiDatagrams {
public:
    // True when `datagram` completes a message (then in `message`); false while chunks of one
    // are still missing, or when the datagram is bad (then `error` is one line).
    bool add(std::string_view datagram, std::string& message, std::string& error);

    // Messages dropped for lost, reordered or oversized chunks.
    std::size_t dropped() const { return mDropped; }

private:
    std::string drop(const std::string& why);

    std::string mParts;     // the chunks of the message being put together
    int mNext = 0;          // the counter expected next; 0 when none is being put together
    bool mSkipping = false; // reported a loss: quiet until the next counter 1
    std::size_t mDropped = 0;
};

} // namespace cliphud
