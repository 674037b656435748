#pragma once
// --record-feed FILE: every message a live feed receives, with its arrival time, as JSON
// lines that `--feed file:FILE` replays with the same timing:
//
//   {"arrival": 0.016204, "line": "{\"id\": \"car7\", \"t\": 3.2, \"position\": [1, 0, -40]}"}
//   {"arrival": 0.050733, "osi": "<base64 of one serialised osi3 message>"}
//
// Arrival times are seconds since the recording started, on the local steady clock. Written
// by the feed's reader thread only; each record is flushed, so a killed viewer loses at most
// the record being written. The file is created fresh (an existing one is replaced only once
// the first record is written, so a failed start loses nothing).

#include "app/tracking/feed_spec.h"

#include <cstdio>
#include <string>
#include <string_view>

namespace cliphud {

class FeedRecorder {
public:
    // Throws BadInputError when FILE cannot be written ("--record-feed out/x.jsonl: ...").
    explicit FeedRecorder(std::string path);
    ~FeedRecorder();
    FeedRecorder(const FeedRecorder&) = delete;
    FeedRecorder& operator=(const FeedRecorder&) = delete;

    // `arrival`: seconds on the steady clock; the first record sets the origin.
    void record(double arrival, FeedSpec::Format format, std::string_view message);
    std::size_t records() const { return mRecords; }
    const std::string& path() const { return mPath; }

private:
    std::string mPath;
    std::string mTemporary;
    std::FILE* mFile = nullptr;
    bool mRenamed = false;
    bool mFailed = false;
    double mOrigin = 0.0;
    std::size_t mRecords = 0;
};

// Base64 (RFC 4648, with padding) of `bytes`, and back; decodeBase64 returns false on any
// character outside the alphabet or a bad length.
std::string encodeBase64(std::string_view bytes);
bool decodeBase64(std::string_view text, std::string& out);

} // namespace cliphud
