// The live feed under load (issue 17, item 6): a sender thread sends N objects (default 1,000)
// at R Hz (default 100) as timed JSON lines, L lines to a datagram (default 25, about 3 KB),
// to 127.0.0.1 where TrackingSources listens through its FeedReader (`--feed udp:`), while
// this thread runs a 60 Hz frame loop calling update(), as the viewer does. At the end it
// counts: datagrams and lines sent, lines the reader received, updates the frame loop dropped
// (the queue was full) or rejected (both logged by TrackingSources, counted from the log),
// the objects in the registry, and the datagrams the kernel dropped for the reader's socket
// (its receive buffer was full: /proc/net/udp's drops column; the sender cannot see those), with
// the machine's UDP InErrors and RcvbufErrors over the run (/proc/net/snmp) beside them. It also
// times each frame's update() (the apply step), on the thread's CPU clock and the wall clock.
//
// Fails (exit 1) when anything was lost: a line received short of those sent, a dropped or
// rejected update, a datagram the kernel dropped, or not every object in the registry. With
// --tolerate-kernel-drops (CTest's form, on machines whose other load may starve the reader
// thread) the kernel's drops are counted, not failed, but every line that reached the reader
// must still be applied and the count must close: lines sent = lines received + the lines of
// the datagrams the kernel dropped.
//
//   build/release/tests/soak/feed_load --seconds 60     # the full minute, by hand
//   feed_load --seconds 2                              # CTest's short form

#include "app/tracking/feed_spec.h"
#include "app/tracking/tracking_sources.h"
#include "render/log.h"
#include "render/scene/scene.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace cliphud;
using Clock = std::chrono::steady_clock;

struct Options {
    double seconds = 60.0;
    int objects = 1000;
    int rate = 100;
    int linesPerDatagram = 25;
    double fps = 60.0;
    bool tolerateKernelDrops = false;
};

bool parseArgs(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--tolerate-kernel-drops") {
            o.tolerateKernelDrops = true;
            continue;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "feed_load: %s needs a value\n", a.c_str());
            return false;
        }
        const double v = std::atof(argv[++i]);
        if (a == "--seconds" && v > 0 && v <= 3600) {
            o.seconds = v;
        } else if (a == "--objects" && v >= 1 && v <= 100000) {
            o.objects = int(v);
        } else if (a == "--rate" && v >= 1 && v <= 1000) {
            o.rate = int(v);
        } else if (a == "--lines-per-datagram" && v >= 1 && v <= 200) {
            o.linesPerDatagram = int(v);
        } else {
            std::fprintf(stderr,
                         "feed_load: bad option %s %s (--seconds S, --objects N, --rate HZ, "
                         "--lines-per-datagram N, --tolerate-kernel-drops)\n",
                         a.c_str(), argv[i]);
            return false;
        }
    }
    return true;
}

// The Udp row of /proc/net/snmp by column name (empty when it cannot be read).
std::map<std::string, long long> udpCounters() {
    std::ifstream in("/proc/net/snmp");
    std::string header, values;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("Udp: ", 0) == 0) {
            if (header.empty()) {
                header = line;
            } else {
                values = line;
                break;
            }
        }
    }
    std::map<std::string, long long> out;
    std::istringstream h(header), v(values);
    std::string name, value;
    h >> name; // "Udp:"
    v >> value;
    while (h >> name && v >> value) {
        out[name] = std::atoll(value.c_str());
    }
    return out;
}

// The receive drops of the UDP socket bound to 127.0.0.1:port (/proc/net/udp's last column),
// or -1 when it is not listed.
long long socketDrops(int port) {
    std::ifstream in("/proc/net/udp");
    char wanted[32];
    std::snprintf(wanted, sizeof wanted, "0100007F:%04X", port);
    for (std::string line; std::getline(in, line);) {
        std::istringstream cells(line);
        std::string slot, local, cell, last;
        cells >> slot >> local;
        if (local != wanted) {
            continue;
        }
        while (cells >> cell) {
            last = cell;
        }
        return std::atoll(last.c_str());
    }
    return -1;
}

// CPU seconds (user + system) each thread of this process has used, by thread id.
std::map<long, double> threadCpu() {
    std::map<long, double> out;
    const double tick = double(sysconf(_SC_CLK_TCK));
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task")) {
        std::ifstream in(entry.path() / "stat");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::size_t close = text.rfind(')');
        if (close == std::string::npos) {
            continue;
        }
        std::istringstream fields(text.substr(close + 2));
        std::string f;
        double utime = 0, stime = 0;
        for (int i = 3; fields >> f; ++i) { // field 3 is the state
            if (i == 14) {
                utime = std::atof(f.c_str());
            } else if (i == 15) {
                stime = std::atof(f.c_str());
                break;
            }
        }
        out[std::atol(entry.path().filename().c_str())] = (utime + stime) / tick;
    }
    return out;
}

double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
}

struct SendCounts {
    std::size_t datagrams = 0, lines = 0, failed = 0, bytes = 0, largest = 0;
    double cpuSeconds = 0.0; // the sender thread's
};

// Sends o.objects timed lines every 1/o.rate s, on schedule (a late tick is sent at once).
void sendFeed(int port, const Options& o, const std::atomic<bool>& stop, SendCounts& counts,
              std::atomic<long>& tid) {
    tid.store(long(gettid()));
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(std::uint16_t(port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const double origin = 1765000000.0; // the sender's clock: Unix time
    const Clock::time_point start = Clock::now();
    const long long ticks = (long long)(o.seconds * o.rate);
    std::string datagram;
    char line[256];
    for (long long k = 0; k < ticks && !stop.load(); ++k) {
        std::this_thread::sleep_until(start +
                                      std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(k / double(o.rate))));
        const double t = k / double(o.rate);
        int inDatagram = 0;
        for (int i = 0; i < o.objects; ++i) {
            // Lanes 3.5 m apart, rows 8 m apart, all driving at 20 m/s along -Z.
            const double x = (i % 40) * 3.5, z = -(i / 40) * 8.0 - 20.0 * t;
            const int n = std::snprintf(line, sizeof line,
                                        "{\"id\":\"vehicle %d\",\"t\":%.3f,\"position\":[%.3f,0,"
                                        "%.3f],\"velocity\":[0,0,-20]}\n",
                                        i, origin + t, x, z);
            datagram.append(line, std::size_t(n));
            if (++inDatagram == o.linesPerDatagram || i + 1 == o.objects) {
                const ssize_t sent = sendto(fd, datagram.data(), datagram.size(), 0,
                                            reinterpret_cast<const sockaddr*>(&to), sizeof to);
                if (sent == ssize_t(datagram.size())) {
                    ++counts.datagrams;
                    counts.lines += std::size_t(inDatagram);
                    counts.bytes += datagram.size();
                    counts.largest = std::max(counts.largest, datagram.size());
                } else {
                    ++counts.failed;
                }
                datagram.clear();
                inDatagram = 0;
            }
        }
    }
    close(fd);
    counts.cpuSeconds = threadCpuSeconds();
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parseArgs(argc, argv, o)) {
        return 2;
    }
    // What TrackingSources logs: its drop and skip lines carry the counts.
    std::mutex logMutex;
    std::vector<std::string> logged;
    setLogSink([&](LogLevel level, std::string_view m) {
        std::lock_guard<std::mutex> lock(logMutex);
        if (level >= LogLevel::Warning) {
            logged.emplace_back(m);
        }
    });
    Scene scene;
    FeedSpec spec = parseFeedSpec("udp:9000");
    spec.port = 0; // any free port: FeedReader reports the one bound
    TrackingSources sources(scene, std::nullopt, spec, FeedClock::Steady);
    const int port = sources.feed()->port();

    const std::map<std::string, long long> before = udpCounters();
    std::atomic<bool> stop{false};
    SendCounts sent;
    std::atomic<long> senderTid{0};
    std::thread sender([&] { sendFeed(port, o, stop, sent, senderTid); });

    std::vector<double> cpuMs, wallMs;
    const Clock::time_point start = Clock::now();
    const auto frameAt = [&](long long i) {
        return start + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(double(i) / o.fps));
    };
    long long frame = 0;
    for (; frame < (long long)(o.seconds * o.fps); ++frame) {
        std::this_thread::sleep_until(frameAt(frame));
        const double c0 = threadCpuSeconds();
        const Clock::time_point w0 = Clock::now();
        sources.update(scene);
        wallMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - w0).count());
        cpuMs.push_back((threadCpuSeconds() - c0) * 1e3);
    }
    sender.join();
    // Let the reader drain what is still in flight: until every line sent is read, or it stops
    // moving for half a second.
    std::size_t lastLines = 0;
    Clock::time_point lastMove = Clock::now();
    while (sources.feed()->lines() < sent.lines &&
           Clock::now() - lastMove < std::chrono::milliseconds(500)) {
        std::this_thread::sleep_until(frameAt(++frame));
        sources.update(scene);
        if (sources.feed()->lines() != lastLines) {
            lastLines = sources.feed()->lines();
            lastMove = Clock::now();
        }
    }
    for (int i = 0; i < 3; ++i) { // whatever the reader pushed since
        std::this_thread::sleep_until(frameAt(++frame));
        sources.update(scene);
    }
    const std::map<std::string, long long> after = udpCounters();
    std::map<long, double> cpu = threadCpu(); // the sender's thread has ended: not listed
    const long mainTid = long(getpid());
    double readerCpu = 0.0; // every other thread: the FeedReader's
    for (const auto& [tid, seconds] : cpu) {
        if (tid != mainTid && tid != senderTid.load()) {
            readerCpu += seconds;
        }
    }
    const long long kernelDrops = socketDrops(port);

    std::size_t dropped = 0, rejected = 0;
    {
        std::lock_guard<std::mutex> lock(logMutex);
        // The count stands just before " updates dropped" / just after "feed: ".
        auto numberBefore = [](const std::string& line, std::size_t end) -> std::size_t {
            std::size_t begin = end;
            while (begin > 0 && std::isdigit(static_cast<unsigned char>(line[begin - 1]))) {
                --begin;
            }
            return begin == end ? 0 : std::stoul(line.substr(begin, end - begin));
        };
        for (const std::string& line : logged) {
            const std::size_t droppedAt = line.find(" updates dropped");
            const std::size_t skippedAt = line.find(" more updates skipped");
            if (droppedAt != std::string::npos) {
                dropped += numberBefore(line, droppedAt);
            } else if (skippedAt != std::string::npos) {
                rejected += numberBefore(line, skippedAt);
            } else if (line.find("(skipped)") != std::string::npos) {
                ++rejected;
            }
        }
    }
    setLogSink({});
    auto delta = [&](const char* name) {
        auto a = after.find(name), b = before.find(name);
        return a == after.end() || b == before.end() ? -1LL : a->second - b->second;
    };
    const std::size_t received = sources.feed()->lines();
    const std::size_t malformed = sources.feed()->malformed();
    const std::size_t objects = sources.objects().size();
    const long long inErrors = delta("InErrors"), rcvbufErrors = delta("RcvbufErrors");

    std::printf("| what | count |\n|---|---:|\n");
    std::printf("| seconds, objects x rate | %.0f s, %d x %d Hz |\n", o.seconds, o.objects, o.rate);
    std::printf("| datagrams sent (lines each) | %zu (%d; largest %zu bytes) |\n", sent.datagrams,
                o.linesPerDatagram, sent.largest);
    std::printf("| datagrams the sender could not send | %zu |\n", sent.failed);
    std::printf("| lines sent | %zu |\n", sent.lines);
    std::printf("| lines received by the reader | %zu |\n", received);
    std::printf("| malformed | %zu |\n", malformed);
    std::printf("| updates dropped by the queue (frame loop behind) | %zu |\n", dropped);
    std::printf("| updates rejected by the registry | %zu |\n", rejected);
    std::printf("| updates applied (received - malformed - dropped - rejected) | %zu |\n",
                received - malformed - dropped - rejected);
    std::printf("| objects in the registry | %zu |\n", objects);
    std::printf("| datagrams the kernel dropped for the reader's socket | %lld |\n", kernelDrops);
    std::printf(
        "| kernel UDP InErrors / RcvbufErrors over the run (whole machine) | %lld / %lld |\n",
        inErrors, rcvbufErrors);
    std::printf("| frames | %zu |\n", cpuMs.size());
    std::printf("| CPU seconds: reader thread / frame loop / sender | %.2f / %.2f / %.2f |\n",
                readerCpu, cpu[mainTid], sent.cpuSeconds);
    std::printf(
        "| reader CPU per line received | %.2f us (one core keeps up with %.0f lines/s) |\n",
        received ? readerCpu / double(received) * 1e6 : 0.0,
        readerCpu > 0 ? double(received) / readerCpu : 0.0);
    std::printf("| update() CPU per frame: median / p99 / max | %.3f / %.3f / %.3f ms |\n",
                percentile(cpuMs, 0.5), percentile(cpuMs, 0.99), percentile(cpuMs, 1.0));
    std::printf("| update() wall per frame: median / p99 / max | %.3f / %.3f / %.3f ms |\n",
                percentile(wallMs, 0.5), percentile(wallMs, 0.99), percentile(wallMs, 1.0));

    bool ok = true;
    auto fail = [&](const std::string& why) {
        std::fprintf(stderr, "feed_load: %s\n", why.c_str());
        ok = false;
    };
    if (sent.failed > 0) {
        fail(std::to_string(sent.failed) + " datagrams could not be sent");
    }
    const bool evenDatagrams = o.objects % o.linesPerDatagram == 0;
    if (!o.tolerateKernelDrops && received != sent.lines) {
        fail("the reader received " + std::to_string(received) + " of " +
             std::to_string(sent.lines) + " lines sent");
    } else if (o.tolerateKernelDrops && evenDatagrams &&
               received +
                       std::size_t(std::max(0LL, kernelDrops)) * std::size_t(o.linesPerDatagram) !=
                   sent.lines) {
        fail("lines sent " + std::to_string(sent.lines) + " != received " +
             std::to_string(received) + " + those in the " + std::to_string(kernelDrops) +
             " datagrams the kernel dropped: lines were lost after they arrived");
    }
    if (malformed + dropped + rejected > 0) {
        fail(std::to_string(malformed) + " malformed, " + std::to_string(dropped) + " dropped, " +
             std::to_string(rejected) + " rejected updates");
    }
    if (kernelDrops != 0 && !(o.tolerateKernelDrops && kernelDrops > 0)) {
        fail("the kernel dropped " + std::to_string(kernelDrops) +
             " datagrams for the reader's socket (its receive buffer was full; -1: not found)");
    }
    if (objects != std::size_t(o.objects)) {
        fail(std::to_string(objects) + " objects in the registry, not " +
             std::to_string(o.objects));
    }
    return ok ? 0 : 1;
}
