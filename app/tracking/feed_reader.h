#pragma once
// The live feed's reader: a background thread that reads JSON lines from standard input (or
// any file descriptor), JSON lines or OSI messages from UDP datagrams on 127.0.0.1:PORT, or
// Foxglove SceneUpdates from a WebSocket server (feed_spec.h), parses them (feed_line.h,
// osi/osi_message.h) and pushes the updates, stamped with their arrival on the steady clock,
// into an UpdateQueue for the frame loop. File replays are not read here (feed_replay.h).
//
// Malformed lines are logged as warnings, one line each naming the source and line
// ("feed udp:9000 line 12: position: expected an array of 3 finite numbers"), at most 5 per
// second; the rest are counted and reported as one line. End of input on a stream ends the
// feed (logged once); the app keeps running. A UDP datagram may hold one or several lines.
// The destructor stops the thread promptly even while it waits for input (poll on the source
// and a self-pipe), and closes what it opened (never the stream it was given).

#include "app/tracking/feed_line.h"
#include "app/tracking/feed_recorder.h"
#include "app/tracking/feed_spec.h"
#include "app/tracking/rate_limit.h"
#include "app/tracking/update_queue.h"

#include <atomic>
#include <memory>
#include <string>
#include <thread>

namespace cliphud {

class FeedReader {
public:
    // Opens the source and starts the thread. Throws std::runtime_error when the UDP port
    // cannot be bound ("feed udp:9000: cannot listen on 127.0.0.1:9000: Address in use").
    // `recorder` (may be null) gets every message received, on the reader's thread.
    FeedReader(const FeedSpec& spec, UpdateQueue& queue, FeedRecorder* recorder = nullptr);
    ~FeedReader();
    FeedReader(const FeedReader&) = delete;
    FeedReader& operator=(const FeedReader&) = delete;

    const std::string& name() const { return mName; }
    // The UDP port actually bound (the chosen one when the spec said 0); 0 for streams.
    int port() const { return mPort; }
    // True once a stream has ended (end of input or a read error); UDP feeds never end.
    bool finished() const { return mFinished.load(); }
    // Lines read so far (blank ones included), and how many of them were malformed.
    std::size_t lines() const { return mLines.load(); }
    std::size_t malformed() const { return mMalformed.load(); }

    // Seconds on the steady clock, the clock of FeedItem::arrival.
    static double now();

private:
    void run();
    void handleLine(std::string_view line, std::size_t maxBytes = kMaxFeedLineBytes);
    void handleOsi(std::string_view datagram);
    void warn(const std::string& origin, const std::string& error);

    UpdateQueue& mQueue;
    FeedRecorder* mRecorder;
    FeedSpec mSpec;
    OsiDatagrams mOsiDatagrams;
    OsiDecoder mOsiDecoder; // remembers the host id and stationary objects between messages
    std::string mName;
    int mSourceFd = -1;
    bool mOwnsSource = false;
    int mPort = 0;
    int mWakeRead = -1;
    int mWakeWrite = -1;
    std::atomic<bool> mStop{false};
    std::atomic<bool> mFinished{false};
    std::atomic<std::size_t> mLines{0};
    std::atomic<std::size_t> mMalformed{0};
    RateLimit mLimit{5, 1.0}; // used by the reader thread only
    std::thread mThread;
    std::unique_ptr<class FoxgloveClient> mFoxglove; // WebSocket feeds, instead of mThread
};

} // namespace cliphud
