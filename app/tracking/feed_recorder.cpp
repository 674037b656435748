#include "app/tracking/feed_recorder.h"

#include "app/exit_codes.h"
#include "render/log.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>

namespace cliphud {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') {
        return c - 'A';
    }
    if (c >= 'a' && c <= 'z') {
        return c - 'a' + 26;
    }
    if (c >= '0' && c <= '9') {
        return c - '0' + 52;
    }
    return c == '+' ? 62 : c == '/' ? 63 : -1;
}

} // namespace

std::string encodeBase64(std::string_view bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) {
            v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        }
        if (i + 2 < bytes.size()) {
            v |= std::uint32_t(std::uint8_t(bytes[i + 2]));
        }
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
    }
    return out;
}

bool decodeBase64(std::string_view text, std::string& out) {
    out.clear();
    if (text.size() % 4 != 0) {
        return false;
    }
    for (std::size_t i = 0; i < text.size(); i += 4) {
        int v[4];
        int pad = 0;
        for (int k = 0; k < 4; ++k) {
            char c = text[i + std::size_t(k)];
            if (c == '=' && i + 4 == text.size() && k >= 2) {
                v[k] = 0;
                ++pad;
                continue;
            }
            if (pad > 0 || (v[k] = base64Value(c)) < 0) {
                return false;
            }
        }
        std::uint32_t w = std::uint32_t(v[0] << 18 | v[1] << 12 | v[2] << 6 | v[3]);
        out += char((w >> 16) & 255);
        if (pad < 2) {
            out += char((w >> 8) & 255);
        }
        if (pad < 1) {
            out += char(w & 255);
        }
    }
    return true;
}

FeedRecorder::FeedRecorder(std::string path) : mPath(std::move(path)) {
    mTemporary = mPath + ".partial";
    mFile = std::fopen(mTemporary.c_str(), "wb");
    if (!mFile) {
        throw BadInputError("--record-feed " + mPath + ": cannot write: " + std::strerror(errno));
    }
}

FeedRecorder::~FeedRecorder() {
    if (mFile) {
        std::fclose(mFile);
    }
    if (!mRenamed) {
        std::remove(mTemporary.c_str());
    }
    if (mRecords > 0) {
        logInfo("--record-feed " + mPath + ": " + std::to_string(mRecords) + " messages");
    }
}

void FeedRecorder::record(double arrival, FeedSpec::Format format, std::string_view message) {
    if (mFailed) {
        return;
    }
    if (mRecords == 0) {
        mOrigin = arrival;
    }
    nlohmann::json record;
    record["arrival"] = arrival - mOrigin;
    if (format == FeedSpec::Format::Osi) {
        record["osi"] = encodeBase64(message);
    } else {
        // Invalid UTF-8 becomes U+FFFD: such a line was not valid JSON live either.
        record["line"] = std::string(message);
    }
    std::string text = record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    text += '\n';
    if (std::fwrite(text.data(), 1, text.size(), mFile) != text.size() || std::fflush(mFile)) {
        logWarning("--record-feed " + mPath + ": cannot write: " + std::strerror(errno) +
                   " (recording stopped)");
        mFailed = true;
        return;
    }
    ++mRecords;
    if (!mRenamed) {
        if (std::rename(mTemporary.c_str(), mPath.c_str()) != 0) {
            logWarning("--record-feed " + mPath + ": cannot create: " + std::strerror(errno) +
                       " (recording stopped)");
            mFailed = true;
            return;
        }
        mRenamed = true;
    }
}

} // namespace cliphud
