#include "app/tracking/osi/osi_trace.h"

#include "app/tracking/osi/osi_message.h"

#include <algorithm>

namespace cliphud {

OsiTraceReader::Result OsiTraceReader::next(std::string& message, std::string& error) {
    if (!mError.empty()) {
        error = mError;
        return Result::Error;
    }
    const std::string at = "message at byte " + std::to_string(mOffset);
    unsigned char prefix[4];
    mIn.read(reinterpret_cast<char*>(prefix), 4);
    const std::streamsize got = mIn.gcount();
    if (got == 0) {
        return Result::End;
    }
    if (got < 4) {
        mError = at + ": the file ends inside its 4-byte length";
    } else if (mOffset == 0 && prefix[0] == 0x1f && prefix[1] == 0x8b) {
        mError = "gzip-compressed OSI trace: unpack it first (gunzip)";
    } else {
        const std::uint32_t length = std::uint32_t(prefix[0]) | std::uint32_t(prefix[1]) << 8 |
                                     std::uint32_t(prefix[2]) << 16 |
                                     std::uint32_t(prefix[3]) << 24;
        if (length > kMaxOsiMessageBytes) {
            mError = at + ": a length of " + std::to_string(length) + " bytes, over the " +
                     std::to_string(kMaxOsiMessageBytes >> 20) + " MiB limit (not an OSI trace?)";
        } else {
            message.clear();
            constexpr std::size_t kPiece = 1 << 20;
            while (message.size() < length) {
                const std::size_t want = std::min<std::size_t>(kPiece, length - message.size());
                const std::size_t had = message.size();
                message.resize(had + want);
                mIn.read(message.data() + had, std::streamsize(want));
                message.resize(had + std::size_t(mIn.gcount()));
                if (std::size_t(mIn.gcount()) < want) {
                    mError = at + ": the file ends " + std::to_string(message.size()) +
                             " bytes into its " + std::to_string(length);
                    break;
                }
            }
            if (mError.empty()) {
                mOffset += 4 + length;
                return Result::Message;
            }
        }
    }
    message.clear();
    error = mError;
    return Result::Error;
}

bool OsiTraceWriter::write(std::string_view message) {
    if (message.size() > kMaxOsiMessageBytes) {
        return false;
    }
    const auto n = std::uint32_t(message.size());
    const char prefix[4] = {char(n & 0xff), char(n >> 8 & 0xff), char(n >> 16 & 0xff),
                            char(n >> 24 & 0xff)};
    mOut.write(prefix, 4);
    mOut.write(message.data(), std::streamsize(message.size()));
    return bool(mOut);
}

} // namespace cliphud
