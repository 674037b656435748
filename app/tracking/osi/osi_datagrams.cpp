#include "app/tracking/osi/osi_datagrams.h"

#include "app/tracking/osi/osi_message.h"

#include <cstdint>
#include <cstring>

namespace cliphud {
namespace {

std::uint32_t littleEndian32(const char* p) {
    const auto* b = reinterpret_cast<const unsigned char*>(p);
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
           std::uint32_t(b[3]) << 24;
}

} // namespace

std::string OsiDatagrams::drop(const std::string& why) {
    mParts.clear();
    mParts.shrink_to_fit();
    mNext = 0;
    ++mDropped;
    mSkipping = true;
    return "OSI chunks: " + why + "; message dropped";
}

bool OsiDatagrams::add(std::string_view datagram, std::string& message, std::string& error) {
    error.clear();
    bool chunk = false;
    std::int64_t counter = 0;
    if (datagram.size() >= 8) {
        const std::uint32_t raw = littleEndian32(datagram.data());
        counter = std::int32_t(raw);
        const std::uint32_t size = littleEndian32(datagram.data() + 4);
        chunk = size == datagram.size() - 8 && counter != 0 &&
                (counter < 0 ? -counter : counter) <= kMaxOsiChunks;
    }
    if (!chunk) {
        if (mNext != 0) {
            // A whole message from the sender replaces the unfinished one.
            mParts.clear();
            mNext = 0;
        }
        mSkipping = false;
        message.assign(datagram);
        return true;
    }
    const std::string_view data = datagram.substr(8);
    const int index = int(counter < 0 ? -counter : counter);
    const bool last = counter < 0;
    if (index == 1) {
        if (mNext != 0) {
            error = drop("chunk " + std::to_string(mNext) + " never came");
            // and this chunk starts the next message
        }
        mSkipping = false;
        mParts.clear();
        mNext = 1;
    } else if (mNext == 0) {
        if (!mSkipping) {
            mSkipping = true;
            ++mDropped;
            error = "OSI chunks: chunk " + std::to_string(index) +
                    " of a message whose first chunk was not received; message dropped";
        }
        return false;
    } else if (index != mNext) {
        error = drop("chunk " + std::to_string(index) + " came when chunk " +
                     std::to_string(mNext) + " was due (lost or out of order)");
        return false;
    }
    if (mParts.size() + data.size() > kMaxOsiMessageBytes) {
        error =
            drop("message over the " + std::to_string(kMaxOsiMessageBytes >> 20) + " MiB limit");
        return false;
    }
    mParts.append(data);
    if (!last) {
        mNext = index + 1;
        return false;
    }
    message.swap(mParts);
    mParts.clear();
    mNext = 0;
    return true;
}

} // namespace cliphud
