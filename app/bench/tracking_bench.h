#pragma once
// `cliphud bench tracking`: how well a timed feed is shown (tracking.delay and
// tracking.maxExtrapolation against the feed's rate), on the CPU, against paths whose truth is
// known analytically: a car on S-curves that brakes and accelerates, lane changes at motorway
// speed, and stop-and-go traffic.
//
// Each path is sampled by a simulated sender (its clock at Unix time) at the configuration's
// rate, with or without velocities, over a network that delays every message by 1 ms plus an
// exponential jitter (mean 5 ms), loses 2 % of them at random and all of them for one second
// in the middle of the run. The messages are written as a --record-feed recording (each line
// with its arrival) and replayed through TrackingSources on the scene clock at 60 fps, the way
// `cliphud render --feed file:` shows them, so the whole path (feed parsing, clock offset,
// registry, interpolation, correction fade) is measured. A configuration's recordings depend
// only on its rate, velocities and the seed, so every delay and extrapolation limit sees the
// same messages.
//
// Per configuration, pooled over the three paths (TrackingBenchRow), outside the outage's
// window (from its start to 2.5 s after its end, on the shown time):
//  * the shown position against the truth at the sender time shown (what interpolation and
//    extrapolation get wrong): mean, 99th percentile, max, metres;
//  * against the truth at the sender's now (what the delay costs on top): mean, p99;
//  * the share of frames shown past the newest sample that had arrived (extrapolated);
//  * the shown marker's acceleration (second difference of the shown position, times fps^2):
//    p99 and max, m/s^2, against the paths' own largest acceleration;
//  * the largest change of the sender's clock offset estimate from one frame to the next
//    (the shown time moves by as much: a new least-delayed message, or an old one leaving
//    the estimate's window);
//  * inside the outage's window: the largest error, and the largest step one frame makes that
//    the truth between the two shown times does not (a jump), metres.

#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace cliphud {

struct TrackingBenchConfig {
    int rateHz = 20;
    bool velocity = false; // the sender sends velocities (Hermite) or positions only (linear)
    double delay = 0.1;
    double maxExtrapolation = 1.0;
    std::string name; // "20 Hz positions, delay 0.1, extrapolation 1"
};

// rates {10, 20, 50, 100} x {positions, velocity} x delay {0, 0.025, 0.05, 0.1, 0.15, 0.2} x
// maxExtrapolation {0.25, 0.5, 1, 2}.
std::vector<TrackingBenchConfig> trackingBenchGrid();

struct TrackingBenchStats {
    std::size_t frames = 0; // measured frames (outside the outage's window)
    double meanError = 0.0, p99Error = 0.0, maxError = 0.0;
    double meanErrorNow = 0.0, p99ErrorNow = 0.0;
    double extrapolatedShare = 0.0;
    double p99Acceleration = 0.0, maxAcceleration = 0.0;
    double outageMaxError = 0.0, outageMaxJump = 0.0;
    double maxOffsetStep = 0.0; // seconds: the clock offset estimate's largest change a frame
};

struct TrackingBenchRow {
    TrackingBenchConfig config;
    std::string path; // a path's name, or "all": the three pooled
    TrackingBenchStats stats;
    std::size_t messages = 0; // sent
    std::size_t lost = 0;     // of them
};

struct TrackingBenchPathInfo {
    std::string name;
    std::string description;
    double maxAcceleration = 0.0; // the truth's own, m/s^2, as the bench measures the shown one
};

class TrackingBench {
public:
    // `seconds` per path (the outage is the second after its middle); scratch files go to a
    // fresh folder under `scratchDir`, removed by the destructor.
    TrackingBench(double seconds, std::uint32_t seed, const std::string& scratchDir);
    ~TrackingBench();
    TrackingBench(const TrackingBench&) = delete;
    TrackingBench& operator=(const TrackingBench&) = delete;

    // One row per path, then the pooled "all" row.
    std::vector<TrackingBenchRow> run(const TrackingBenchConfig& config);

    std::vector<TrackingBenchPathInfo> paths() const;
    double seconds() const { return mSeconds; }
    double fps() const { return kFps; }
    double outageStart() const { return mSeconds * 0.5; }

    static constexpr double kFps = 60.0;
    static constexpr double kOutageSeconds = 1.0;
    static constexpr double kLoss = 0.02;
    static constexpr double kJitterMean = 0.005;
    static constexpr double kBaseLatency = 0.001;

private:
    struct Recording {
        int path = 0, rateHz = 0;
        bool velocity = false;
        std::string file;
        std::size_t messages = 0, lost = 0;
        std::vector<std::pair<double, double>> arrivals; // (arrival, sent), by arrival
    };
    // The messages of one path at one rate, written once as a recording and kept.
    const Recording& recording(int path, int rateHz, bool velocity);

    double mSeconds;
    std::uint32_t mSeed;
    std::string mDir;
    std::deque<Recording> mRecordings; // references to them stay valid
};

} // namespace cliphud
