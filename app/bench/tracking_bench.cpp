#include "app/bench/tracking_bench.h"

#include "app/bench/report_files.h"
#include "app/tracking/feed_spec.h"
#include "app/tracking/tracking_sources.h"
#include "render/log.h"
#include "render/scene/scene.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <random>

namespace cliphud {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOrigin = 1765000000.0; // the sender's clock: Unix time
constexpr double kWarmUp = 1.0;          // seconds of feed before frames are measured
constexpr double kAfterOutage = 2.5;     // the outage's window goes on this long after it

struct Truth {
    glm::dvec3 position;
    glm::dvec3 velocity;
};

// A car on S-curves (3.5 m either side, 120 m apart) whose speed swings between 9 and 21 m/s
// every 8 s: braking into and accelerating out of the bends.
Truth curves(double t) {
    constexpr double kT = 8.0, kV = 15.0, kSwing = 6.0, kA = 3.5, kLambda = 120.0;
    const double w = 2.0 * kPi / kT;
    const double s = kV * t + kSwing / w * (1.0 - std::cos(w * t));
    const double v = kV + kSwing * std::sin(w * t);
    const double k = 2.0 * kPi / kLambda;
    return {{kA * std::sin(k * s), 0.0, -s}, {kA * k * std::cos(k * s) * v, 0.0, -v}};
}

// Lane changes at 25 m/s: 3.5 m across in 3 s (a quintic, no jerk at the ends), left and back
// every 6 s.
Truth laneChanges(double t) {
    constexpr double kV = 25.0, kLane = 3.5, kChange = 3.0, kPeriod = 6.0;
    const double cycle = std::floor(t / kPeriod);
    const bool back = std::fmod(std::fabs(cycle), 2.0) == 1.0;
    const double u = std::clamp((t - cycle * kPeriod) / kChange, 0.0, 1.0);
    const double q = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    const double dq = 30.0 * u * u * (1.0 - u) * (1.0 - u) / kChange;
    const double from = back ? kLane : 0.0, to = back ? 0.0 : kLane;
    return {{from + (to - from) * q, 0.0, -kV * t}, {(to - from) * dq, 0.0, -kV}};
}

// Stop and go, every 12 s: 2.5 m/s^2 up to 12 m/s, 2.2 s at that speed, 4 m/s^2 braking to a
// stop, 2 s standing.
Truth stopAndGo(double t) {
    constexpr double kUp = 2.5, kTop = 12.0, kDown = 4.0, kCruise = 2.2, kStand = 2.0;
    constexpr double tUp = kTop / kUp, tDown = kTop / kDown;
    constexpr double dUp = 0.5 * kTop * tUp, dCruise = kTop * kCruise, dDown = 0.5 * kTop * tDown;
    constexpr double period = tUp + kCruise + tDown + kStand;
    const double cycle = std::floor(t / period);
    double p = t - cycle * period;
    double s = cycle * (dUp + dCruise + dDown), v = 0.0;
    if (p < tUp) {
        s += 0.5 * kUp * p * p;
        v = kUp * p;
    } else if ((p -= tUp) < kCruise) {
        s += dUp + kTop * p;
        v = kTop;
    } else if ((p -= kCruise) < tDown) {
        s += dUp + dCruise + kTop * p - 0.5 * kDown * p * p;
        v = kTop - kDown * p;
    } else {
        s += dUp + dCruise + dDown;
    }
    return {{1.75, 0.0, -s}, {0.0, 0.0, -v}};
}

struct PathDef {
    const char* name;
    const char* description;
    Truth (*truth)(double);
};

constexpr PathDef kPaths[] = {
    {"curves", "S-curves (3.5 m either side, 120 m apart), speed 9 to 21 m/s every 8 s", curves},
    {"lane change", "25 m/s, a 3.5 m lane change in 3 s, left and back every 6 s", laneChanges},
    {"stop and go", "2.5 m/s^2 to 12 m/s, cruise 2.2 s, brake at 4 m/s^2, stand 2 s", stopAndGo},
};
constexpr int kPathCount = int(sizeof kPaths / sizeof kPaths[0]);

std::string trimmed(double v) {
    std::string s = formatNumber("%.3f", v);
    while (s.back() == '0') {
        s.pop_back();
    }
    if (s.back() == '.') {
        s.pop_back();
    }
    return s;
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) {
        return 0.0;
    }
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size())));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

// What one path's frames measured, kept whole so the paths can be pooled.
struct Samples {
    std::vector<double> error, errorNow, acceleration;
    std::size_t extrapolated = 0;
    double outageMaxError = 0.0, outageMaxJump = 0.0;
    double maxOffsetStep = 0.0;

    void add(const Samples& o) {
        error.insert(error.end(), o.error.begin(), o.error.end());
        errorNow.insert(errorNow.end(), o.errorNow.begin(), o.errorNow.end());
        acceleration.insert(acceleration.end(), o.acceleration.begin(), o.acceleration.end());
        extrapolated += o.extrapolated;
        outageMaxError = std::max(outageMaxError, o.outageMaxError);
        outageMaxJump = std::max(outageMaxJump, o.outageMaxJump);
        maxOffsetStep = std::max(maxOffsetStep, o.maxOffsetStep);
    }
    TrackingBenchStats stats() const {
        TrackingBenchStats s;
        s.frames = error.size();
        if (!error.empty()) {
            double sum = 0.0, sumNow = 0.0;
            for (std::size_t i = 0; i < error.size(); ++i) {
                sum += error[i];
                sumNow += errorNow[i];
            }
            s.meanError = sum / double(error.size());
            s.meanErrorNow = sumNow / double(error.size());
            s.maxError = *std::max_element(error.begin(), error.end());
            s.extrapolatedShare = double(extrapolated) / double(error.size());
        }
        s.p99Error = percentile(error, 0.99);
        s.p99ErrorNow = percentile(errorNow, 0.99);
        s.p99Acceleration = percentile(acceleration, 0.99);
        s.maxAcceleration = acceleration.empty()
                                ? 0.0
                                : *std::max_element(acceleration.begin(), acceleration.end());
        s.outageMaxError = outageMaxError;
        s.outageMaxJump = outageMaxJump;
        s.maxOffsetStep = maxOffsetStep;
        return s;
    }
};

struct Message {
    int path;
    double sent; // on the sender's clock, less kOrigin
    double arrival;
};

} // namespace

std::vector<TrackingBenchConfig> trackingBenchGrid() {
    std::vector<TrackingBenchConfig> grid;
    for (int rate : {10, 20, 50, 100}) {
        for (bool velocity : {false, true}) {
            for (double delay : {0.0, 0.025, 0.05, 0.1, 0.15, 0.2}) {
                for (double maxExtrapolation : {0.25, 0.5, 1.0, 2.0}) {
                    TrackingBenchConfig c;
                    c.rateHz = rate;
                    c.velocity = velocity;
                    c.delay = delay;
                    c.maxExtrapolation = maxExtrapolation;
                    c.name = std::to_string(rate) + " Hz " + (velocity ? "velocity" : "positions") +
                             ", delay " + trimmed(delay) + ", extrapolation " +
                             trimmed(maxExtrapolation);
                    grid.push_back(c);
                }
            }
        }
    }
    return grid;
}

TrackingBench::TrackingBench(double seconds, std::uint32_t seed, const std::string& scratchDir)
    : mSeconds(seconds), mSeed(seed) {
    mDir =
        (std::filesystem::path(scratchDir) / ("cliphud-bench-tracking-" + std::to_string(getpid())))
            .string();
    std::filesystem::create_directories(mDir);
}

TrackingBench::~TrackingBench() {
    std::error_code ec;
    std::filesystem::remove_all(mDir, ec);
}

std::vector<TrackingBenchPathInfo> TrackingBench::paths() const {
    std::vector<TrackingBenchPathInfo> out;
    for (const PathDef& p : kPaths) {
        TrackingBenchPathInfo info;
        info.name = p.name;
        info.description = p.description;
        for (int i = int(kWarmUp * kFps); i + 1 <= int(mSeconds * kFps); ++i) {
            const glm::dvec3 a = p.truth((i - 1) / kFps).position;
            const glm::dvec3 b = p.truth(i / kFps).position;
            const glm::dvec3 c = p.truth((i + 1) / kFps).position;
            info.maxAcceleration =
                std::max(info.maxAcceleration, glm::length(a - 2.0 * b + c) * kFps * kFps);
        }
        out.push_back(info);
    }
    return out;
}

const TrackingBench::Recording& TrackingBench::recording(int path, int rateHz, bool velocity) {
    for (const Recording& r : mRecordings) {
        if (r.path == path && r.rateHz == rateHz && r.velocity == velocity) {
            return r;
        }
    }
    // The same network for a rate with and without velocities: seeded by rate and path only.
    std::mt19937 random(mSeed + std::uint32_t(rateHz) * 7919u + std::uint32_t(path) * 104729u);
    std::exponential_distribution<double> jitter(1.0 / kJitterMean);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<std::pair<double, std::string>> arrivals;
    Recording r;
    r.path = path;
    r.rateHz = rateHz;
    r.velocity = velocity;
    const PathDef& def = kPaths[path];
    for (int k = 0; k <= int(std::floor(mSeconds * rateHz)); ++k) {
        const double t = double(k) / rateHz;
        const double arrival = t + kBaseLatency + jitter(random);
        const bool drop =
            uniform(random) < kLoss || (t >= outageStart() && t < outageStart() + kOutageSeconds);
        ++r.messages;
        if (drop) {
            ++r.lost;
            continue;
        }
        const Truth truth = def.truth(t);
        nlohmann::json line = {
            {"id", def.name},
            {"t", kOrigin + t},
            {"position", {truth.position.x, truth.position.y, truth.position.z}}};
        if (velocity) {
            line["velocity"] = {truth.velocity.x, truth.velocity.y, truth.velocity.z};
        }
        nlohmann::json record = {{"arrival", arrival}, {"line", line.dump()}};
        arrivals.push_back({arrival, record.dump()});
        r.arrivals.push_back({arrival, t});
    }
    // A replay releases in file order: the file is in arrival order, as a recording is (the
    // jitter reorders some messages, which the registry must take out of order).
    std::stable_sort(arrivals.begin(), arrivals.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::sort(r.arrivals.begin(), r.arrivals.end());
    std::string text;
    for (const auto& a : arrivals) {
        text += a.second + "\n";
    }
    r.file = mDir + "/" + std::to_string(path) + "_" + std::to_string(rateHz) +
             (velocity ? "_v" : "_p") + ".jsonl";
    writeTextFile(r.file, text);
    mRecordings.push_back(std::move(r));
    return mRecordings.back();
}

std::vector<TrackingBenchRow> TrackingBench::run(const TrackingBenchConfig& config) {
    std::vector<TrackingBenchRow> rows;
    Samples all;
    std::size_t allMessages = 0, allLost = 0;
    TrackingOptions options = kTrackingDefaults;
    options.delay = float(config.delay);
    options.maxExtrapolation = float(config.maxExtrapolation);
    // Removal and staleness are not measured here; the outage must not remove the car.
    options.staleAfter = 3600.0f;
    options.removeAfter = 3600.0f;
    const double delay = double(options.delay);
    // Each replay says it started; warnings (a malformed line would be a bug here) still show.
    setLogSink([](LogLevel level, std::string_view m) {
        if (level >= LogLevel::Warning) {
            std::fprintf(stderr, "cliphud: %s: %.*s\n", logLevelName(level), int(m.size()),
                         m.data());
        }
    });
    for (int path = 0; path < kPathCount; ++path) {
        const PathDef& def = kPaths[path];
        TrackingBenchRow row;
        row.config = config;
        row.path = def.name;
        const Recording& rec = recording(path, config.rateHz, config.velocity);
        const std::string& file = rec.file;
        const std::vector<std::pair<double, double>>& arrived = rec.arrivals;
        row.messages = rec.messages;
        row.lost = rec.lost;
        Scene scene;
        TrackingSources sources(scene, std::nullopt, parseFeedSpec("file:" + file),
                                FeedClock::Scene);
        Samples samples;
        const int frames = int(std::floor(mSeconds * kFps));
        std::vector<glm::dvec3> shown(std::size_t(frames), glm::dvec3(NAN));
        std::vector<double> shownTime(std::size_t(frames), NAN);
        double lastOffset = NAN;
        for (int i = 0; i < frames; ++i) {
            const double now = i / kFps;
            sources.update(scene, now, options);
            // The offset the frame showed with (it follows the estimate gently).
            const double offset = sources.feedNow() - sources.senderTimeShown() - delay;
            if (i >= int(kWarmUp * kFps) && std::isfinite(lastOffset)) {
                samples.maxOffsetStep =
                    std::max(samples.maxOffsetStep, std::fabs(offset - lastOffset));
            }
            lastOffset = sources.clockOffset().known() ? offset : NAN;
            const TrackedObject* o = sources.registry().find(def.name);
            if (o) {
                shown[std::size_t(i)] = glm::dvec3(o->position);
                shownTime[std::size_t(i)] = sources.senderTimeShown() - kOrigin;
            }
        }
        // The newest sample that had arrived by each frame.
        std::vector<double> newest(std::size_t(frames), -INFINITY);
        {
            std::size_t m = 0;
            double best = -INFINITY;
            for (int i = 0; i < frames; ++i) {
                while (m < arrived.size() && arrived[m].first <= i / kFps) {
                    best = std::max(best, arrived[m].second);
                    ++m;
                }
                newest[std::size_t(i)] = best;
            }
        }
        const double outageFrom = outageStart();
        const double outageTo = outageStart() + kOutageSeconds + kAfterOutage;
        auto measured = [&](int i) {
            return i >= int(kWarmUp * kFps) && i < frames &&
                   std::isfinite(shownTime[std::size_t(i)]);
        };
        auto inOutage = [&](int i) {
            const double s = shownTime[std::size_t(i)];
            return s >= outageFrom && s <= outageTo;
        };
        for (int i = 0; i < frames; ++i) {
            if (!measured(i)) {
                continue;
            }
            const std::size_t k = std::size_t(i);
            const double error = glm::length(shown[k] - def.truth(shownTime[k]).position);
            if (inOutage(i)) {
                samples.outageMaxError = std::max(samples.outageMaxError, error);
                if (measured(i - 1)) {
                    const glm::dvec3 step = shown[k] - shown[k - 1];
                    const glm::dvec3 truthStep =
                        def.truth(shownTime[k]).position - def.truth(shownTime[k - 1]).position;
                    samples.outageMaxJump =
                        std::max(samples.outageMaxJump, glm::length(step - truthStep));
                }
                continue;
            }
            samples.error.push_back(error);
            samples.errorNow.push_back(glm::length(shown[k] - def.truth(i / kFps).position));
            if (shownTime[k] > newest[k] + 1e-9) {
                ++samples.extrapolated;
            }
            if (measured(i - 1) && measured(i + 1)) {
                samples.acceleration.push_back(
                    glm::length(shown[k - 1] - 2.0 * shown[k] + shown[k + 1]) * kFps * kFps);
            }
        }
        row.stats = samples.stats();
        all.add(samples);
        allMessages += row.messages;
        allLost += row.lost;
        rows.push_back(row);
    }
    setLogSink({});
    TrackingBenchRow pooled;
    pooled.config = config;
    pooled.path = "all";
    pooled.stats = all.stats();
    pooled.messages = allMessages;
    pooled.lost = allLost;
    rows.push_back(pooled);
    return rows;
}

} // namespace cliphud
