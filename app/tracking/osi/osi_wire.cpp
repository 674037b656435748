#include "app/tracking/osi/osi_wire.h"

namespace cliphud {

bool WireWalk::fail() {
    mFailed = true;
    mFailedAt = mAt;
    return false;
}

bool WireWalk::varint(std::uint64_t& value) {
    value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
        if (mAt >= mBytes.size()) {
            return false;
        }
        const auto byte = static_cast<std::uint8_t>(mBytes[mAt++]);
        value |= std::uint64_t(byte & 0x7f) << shift;
        if ((byte & 0x80) == 0) {
            return true;
        }
    }
    return false; // more than 10 bytes
}

bool WireWalk::next(WireField& field) {
    if (mFailed || mAt >= mBytes.size()) {
        return false;
    }
    const std::size_t start = mAt;
    std::uint64_t tag = 0;
    if (!varint(tag) || tag >> 3 == 0 || tag >> 3 > 0x1fffffff) {
        mAt = start;
        return fail();
    }
    field.number = std::uint32_t(tag >> 3);
    field.type = int(tag & 7);
    field.payload = {};
    std::uint64_t value = 0;
    switch (field.type) {
    case 0:
        if (!varint(value)) {
            return fail();
        }
        return true;
    case 1:
    case 5: {
        const std::size_t size = field.type == 1 ? 8 : 4;
        if (mBytes.size() - mAt < size) {
            return fail();
        }
        mAt += size;
        return true;
    }
    case 2:
        if (!varint(value) || value > mBytes.size() - mAt) {
            return fail();
        }
        field.payload = mBytes.substr(mAt, std::size_t(value));
        mAt += std::size_t(value);
        return true;
    default:
        mAt = start;
        return fail();
    }
}

} // namespace cliphud
