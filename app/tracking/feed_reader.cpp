#include "app/tracking/feed_reader.h"

#include "app/exit_codes.h"
#include "app/tracking/feed_line.h"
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

double secondsNow() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

std::string FeedSpec::name() const {
    if (source == Source::Udp) {
        return "udp:" + std::to_string(port);
    }
    return fd == 0 ? "stdin" : "fd " + std::to_string(fd);
}

FeedSpec parseFeedSpec(const std::string& text) {
    FeedSpec spec;
    if (text == "stdin" || text == "-") {
        return spec;
    }
    const std::string prefix = "udp:";
    if (text.rfind(prefix, 0) == 0) {
        std::string digits = text.substr(prefix.size());
        bool ok = !digits.empty() && digits.size() <= 5 &&
                  digits.find_first_not_of("0123456789") == std::string::npos;
        int port = ok ? std::stoi(digits) : 0;
        if (ok && port >= 1 && port <= 65535) {
            spec.source = FeedSpec::Source::Udp;
            spec.port = port;
            return spec;
        }
    }
    throw UsageError("--feed: expected stdin or udp:PORT (PORT 1-65535), got '" + text + "'");
}

FeedReader::FeedReader(const FeedSpec& spec, UpdateQueue& queue)
    : mQueue(queue), mName(spec.name()) {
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
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(std::uint16_t(spec.port));
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK); // local processes only, by design
        socklen_t len = sizeof addr;
        if (mSourceFd < 0 || bind(mSourceFd, reinterpret_cast<sockaddr*>(&addr), len) != 0 ||
            getsockname(mSourceFd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
            std::string why = std::strerror(errno);
            if (mOwnsSource) {
                close(mSourceFd);
            }
            close(mWakeRead);
            close(mWakeWrite);
            throw std::runtime_error("feed " + mName + ": cannot listen on 127.0.0.1:" +
                                     std::to_string(spec.port) + ": " + why);
        }
        mPort = ntohs(addr.sin_port);
        mName = "udp:" + std::to_string(mPort);
    }
    mThread = std::thread([this] { run(); });
}

FeedReader::~FeedReader() {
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

void FeedReader::handleLine(std::string_view line) {
    std::size_t number = mLines.fetch_add(1) + 1;
    FeedLine parsed = parseFeedLine(line);
    std::string origin = "feed " + mName + " line " + std::to_string(number);
    if (parsed.kind == FeedLine::Kind::Update) {
        mQueue.push({std::move(parsed.update), std::move(origin)});
    } else if (parsed.kind == FeedLine::Kind::Error) {
        mMalformed.fetch_add(1);
        if (mLimit.admit(secondsNow())) {
            logWarning(origin + ": " + parsed.error + " (skipped)");
        }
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
        if (std::size_t n = mLimit.takeSuppressed(secondsNow())) {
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
