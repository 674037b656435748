#pragma once
// A walk over the top level of a protobuf message's wire format, without parsing it: the
// fields in order, each with its number, wire type and (for length-delimited fields) its
// payload. Used to tell a GroundTruth from a SensorView and to count repeated objects before
// protobuf allocates them (an empty object is two bytes on the wire and far more in memory).
// Groups (wire types 3 and 4) are refused: OSI has none, and text sent by mistake ('{' is a
// group start) is reported instead of read as an empty message.

#include <cstdint>
#include <string_view>

namespace cliphud {

struct WireField {
    std::uint32_t number = 0;
    int type = 0;             // 0 varint, 1 fixed64, 2 length-delimited, 5 fixed32
    std::string_view payload; // type 2 only
};

class WireWalk {
public:
    explicit WireWalk(std::string_view bytes) : mBytes(bytes) {}
    // False at the end or on bad wire format (then failed() is true and failedAt() the byte).
    bool next(WireField& field);
    bool failed() const { return mFailed; }
    std::size_t failedAt() const { return mFailedAt; }

private:
    bool varint(std::uint64_t& value);
    bool fail();

    std::string_view mBytes;
    std::size_t mAt = 0;
    bool mFailed = false;
    std::size_t mFailedAt = 0;
};

} // namespace cliphud
