#pragma once
// OSI trace files (.osi, OSI's "single channel binary trace file"): serialised messages of one
// type, each preceded by its length as a 4-byte little-endian unsigned integer that does not
// count itself. esmini's --osi_file writes them.
//
// The reader never allocates more than a message it has the bytes for: a length over
// kMaxOsiMessageBytes is an error, and a message is read in pieces so a lying length at the end
// of a short file costs what the file holds. Errors name the byte offset of the message
// ("message at byte 1204: the file ends 96 bytes into its 5120"). A gzip-compressed trace
// (esmini can write those) is recognised and refused with a hint.

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>

namespace cliphud {

class OsiTraceReader {
public:
    enum class Result { Message, End, Error };
    explicit OsiTraceReader(std::istream& in) : mIn(in) {}
    // Message: the next message is in `message`. End: the file ended cleanly between messages.
    // Error: `error` says what is wrong; every later call returns Error too.
    Result next(std::string& message, std::string& error);
    // Byte offset of the next length prefix.
    std::uint64_t offset() const { return mOffset; }

private:
    std::istream& mIn;
    std::uint64_t mOffset = 0;
    std::string mError;
};

class OsiTraceWriter {
public:
    explicit OsiTraceWriter(std::ostream& out) : mOut(out) {}
    // False when the message is over kMaxOsiMessageBytes or the stream failed.
    bool write(std::string_view message);

private:
    std::ostream& mOut;
};

} // namespace cliphud
