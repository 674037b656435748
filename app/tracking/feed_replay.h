#pragma once
// `--feed file:PATH`: a feed replayed from a file, read on the frame loop's thread (a file
// never blocks for long) so that what a frame sees depends only on the feed clock's now:
// release(now) hands over every message whose arrival is at or before now, in file order.
//
// JSON lines (not .osi): each line is a feed line (feed_line.h: ours or a Foxglove
// SceneUpdate), arriving at its time relative to the file's first time ("t" of the first
// timed line arrives at 0; an untimed line arrives with the line before it), or a record that
// --record-feed wrote ({"arrival": s, "line": ...} or {"arrival": s, "osi": base64}), arriving
// when it arrived then. An .osi file is an OSI trace (each message preceded by its length, a
// 4-byte little-endian integer), each message arriving at its timestamp relative to the
// first's. Malformed lines and messages are skipped with the feed's rate-limited warnings.

#include "app/tracking/feed_spec.h"
#include "app/tracking/rate_limit.h"
#include "app/tracking/update_queue.h"

#include "app/tracking/osi/osi_message.h"
#include "app/tracking/osi/osi_trace.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cliphud {

class FeedReplay {
public:
    // Throws BadInputError when the file cannot be opened ("feed file:x.jsonl: cannot read:
    // No such file or directory").
    explicit FeedReplay(const FeedSpec& spec);
    ~FeedReplay();
    FeedReplay(const FeedReplay&) = delete;
    FeedReplay& operator=(const FeedReplay&) = delete;

    // Appends to `out` the updates of every message that arrives at or before `now`.
    void release(double now, std::vector<FeedItem>& out);

    const std::string& name() const { return mName; }
    bool finished() const { return mFinished && mPending.empty(); }
    std::size_t messages() const { return mMessages; }
    std::size_t malformed() const { return mMalformed; }

private:
    // Reads the next message into mPending (empty at the end of the file).
    void readNext();
    bool readLine(std::string& line);
    bool readOsi(std::string& message);
    void decodeLine(const std::string& line, std::size_t number);
    void decodeOsi(const std::string& message, std::optional<double> arrival, std::size_t number);
    void schedule(std::vector<TrackUpdate> updates, std::optional<double> arrival,
                  std::string origin);
    void warn(const std::string& origin, const std::string& error);

    FeedSpec mSpec;
    std::string mName;
    std::FILE* mFile = nullptr; // JSON lines
    std::ifstream mTraceFile;   // an OSI trace
    std::unique_ptr<OsiTraceReader> mTrace;
    OsiDecoder mOsiDecoder;
    bool mFinished = false;
    std::vector<FeedItem> mPending; // the next message's updates, all with one arrival
    std::optional<double> mFirstTime;
    double mLastArrival = 0.0;
    std::size_t mMessages = 0;
    std::size_t mMalformed = 0;
    RateLimit mLimit{5, 1.0};
};

} // namespace cliphud
