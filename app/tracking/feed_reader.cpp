#include "app/tracking/feed_reader.h"

#include "app/exit_codes.h"
#include "app/tracking/feed_line.h"
#include "app/tracking/foxglove/foxglove_client.h"
#include "app/tracking/foxglove/scene_update.h"
#include "render/log.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace cliphud {
namespace {

constexpr int kPollMs = 250; // also how soon the end of a flood of bad lines is reported
constexpr std::size_t kChunkBytes = 65536;
constexpr int kReceiveBufferBytes = 8 << 20;

} // namespace

double FeedReader::now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

FeedReader::FeedReader(const FeedSpec& spec, UpdateQueue& queue, FeedRecorder* recorder)
    : mQueue(queue), mRecorder(recorder), mSpec(spec), mOsiDecoder(spec.osi), mName(spec.name()) {
    if (spec.source == FeedSpec::Source::File) {
        throw std::logic_error("FeedReader: file feeds are replayed by FeedReplay");
    }
    if (spec.source == FeedSpec::Source::WebSocket) {
        mFoxglove = std::make_unique<FoxgloveClient>(
            spec, [this](std::string_view json) { handleLine(json, kMaxSceneUpdateBytes); });
        return;
    }
    int wake[2];
    if (pipe2(wake, O_CLOEXEC | O_NONBLOCK) != 0) {
        throw std::runtime_error("feed " + mName + ": pipe: " + std::strerror(errno));
    }
    mWakeRead = wake[0];
    mWakeWrite = wake[1];
    if (spec.source == FeedSpec::Source::Stream) {
        mSourceFd = spec.fd;
    } else {
        mSourceFd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        mOwnsSource = mSourceFd >= 0;
        // A receive buffer for about half a second of 1,000 objects at 100 Hz, so a reader
        // thread the scheduler holds off for a while loses nothing (the default, about 200 KiB,
        // holds one 10 ms tick of them; tests/soak/feed_load measures it). The kernel caps it
        // at net.core.rmem_max; failing is harmless (the default stays).
        setsockopt(mSourceFd, SOL_SOCKET, SO_RCVBUF, &kReceiveBufferBytes,
                   sizeof kReceiveBufferBytes);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(std::uint16_t(spec.port));
        // 127.0.0.1 (local processes only) unless the spec names another address.
        inet_pton(AF_INET, spec.address.c_str(), &addr.sin_addr);
        socklen_t len = sizeof addr;
        if (mSourceFd < 0 || bind(mSourceFd, reinterpret_cast<sockaddr*>(&addr), len) != 0 ||
            getsockname(mSourceFd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
            std::string why = std::strerror(errno);
            if (mOwnsSource) {
                close(mSourceFd);
            }
            close(mWakeRead);
            close(mWakeWrite);
            throw std::runtime_error("feed " + mName + ": cannot listen on " + spec.address + ":" +
                                     std::to_string(spec.port) + ": " + why);
        }
        mPort = ntohs(addr.sin_port);
        mSpec.port = mPort;
        mName = mSpec.name();
    }
    mThread = std::thread([this] { run(); });
}

FeedReader::~FeedReader() {
    if (mFoxglove) {
        mFoxglove.reset();
        return;
    }
    mStop.store(true);
    char byte = 1;
    // The pipe is non-blocking and only needs one byte in it; a full pipe is as good.
    [[maybe_unused]] ssize_t n = write(mWakeWrite, &byte, 1);
    mThread.join();
    if (mOwnsSource) {
        close(mSourceFd);
    }
    close(mWakeRead);
    close(mWakeWrite);
}

void FeedReader::warn(const std::string& origin, const std::string& error) {
    mMalformed.fetch_add(1);
    if (mLimit.admit(now())) {
        logWarning(origin + ": " + error + " (skipped)");
    }
}

void FeedReader::handleLine(std::string_view line, std::size_t maxBytes) {
    const double arrival = now();
    std::size_t number = mLines.fetch_add(1) + 1;
    if (mRecorder) {
        mRecorder->record(arrival, FeedSpec::Format::Json, line);
    }
    FeedLine parsed = parseFeedLine(line, maxBytes);
    std::string origin = "feed " + mName + " line " + std::to_string(number);
    if (parsed.kind == FeedLine::Kind::Update) {
        for (TrackUpdate& u : parsed.updates) {
            mQueue.push({std::move(u), origin, arrival});
        }
    } else if (parsed.kind == FeedLine::Kind::Error) {
        warn(origin, parsed.error);
    }
}

void FeedReader::handleOsi(std::string_view datagram) {
    const double arrival = now();
    std::string message, error;
    if (!mOsiDatagrams.add(datagram, message, error)) {
        if (!error.empty()) {
            warn("feed " + mName + " datagram", error);
        }
        return;
    }
    std::size_t number = mLines.fetch_add(1) + 1;
    if (mRecorder) {
        mRecorder->record(arrival, FeedSpec::Format::Osi, message);
    }
    std::vector<TrackUpdate> updates;
    error = mOsiDecoder.decode(message, updates);
    std::string origin = "feed " + mName + " message " + std::to_string(number);
    if (!error.empty()) {
        warn(origin, error);
        return;
    }
    for (TrackUpdate& u : updates) {
        mQueue.push({std::move(u), origin, arrival});
    }
}

void FeedReader::run() {
    std::vector<char> buffer(kChunkBytes);
    std::string partial; // a stream's line so far
    bool skippingLongLine = false;
    const bool stream = !mOwnsSource;
    while (!mStop.load()) {
        pollfd fds[2] = {{mSourceFd, POLLIN, 0}, {mWakeRead, POLLIN, 0}};
        int ready = poll(fds, 2, kPollMs);
        if (std::size_t n = mLimit.takeSuppressed(now())) {
            logWarning("feed " + mName + ": " + std::to_string(n) +
                       " more malformed lines skipped without a message");
        }
        if (ready < 0 && errno == EINTR) {
            continue;
        }
        if (ready < 0 || mStop.load()) {
            break;
        }
        if (!(fds[0].revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL))) {
            continue;
        }
        ssize_t got = stream ? read(mSourceFd, buffer.data(), buffer.size())
                             : recv(mSourceFd, buffer.data(), buffer.size(), 0);
        if (got < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) {
            continue;
        }
        if (got < 0 && !stream) {
            continue; // a datagram error (e.g. ICMP) is not the end of a UDP feed
        }
        if (got <= 0) {
            if (!partial.empty()) {
                handleLine(partial);
            }
            logInfo("feed " + mName + ": " + (got == 0 ? "end of input" : "read error") +
                    " after " + std::to_string(mLines.load()) + " lines (" +
                    std::to_string(mMalformed.load()) + " malformed)");
            mFinished.store(true);
            break;
        }
        std::string_view chunk(buffer.data(), std::size_t(got));
        if (!stream && mSpec.format == FeedSpec::Format::Osi) {
            handleOsi(std::string_view(buffer.data(), std::size_t(got)));
            continue;
        }
        if (!stream) {
            // Each datagram is whole: its lines end at '\n' or at its end.
            while (!chunk.empty()) {
                std::size_t end = chunk.find('\n');
                handleLine(chunk.substr(0, end));
                chunk = end == std::string_view::npos ? std::string_view() : chunk.substr(end + 1);
            }
            continue;
        }
        while (!chunk.empty()) {
            std::size_t end = chunk.find('\n');
            std::string_view piece = chunk.substr(0, end);
            if (!skippingLongLine) {
                partial.append(piece);
            }
            if (partial.size() > kMaxFeedLineBytes && !skippingLongLine) {
                handleLine(partial); // reported as too long
                partial.clear();
                skippingLongLine = true;
            }
            if (end == std::string_view::npos) {
                break;
            }
            if (!skippingLongLine) {
                handleLine(partial);
            }
            partial.clear();
            skippingLongLine = false;
            chunk = chunk.substr(end + 1);
        }
    }
    if (std::size_t n = mLimit.takeSuppressed(std::numeric_limits<double>::infinity())) {
        logWarning("feed " + mName + ": " + std::to_string(n) +
                   " more malformed lines skipped without a message");
    }
}

} // namespace cliphud
