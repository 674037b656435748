#include "app/bench/tracking_report.h"

#include "app/bench/report_files.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace cliphud {
namespace {

// Equal as settings are: the defaults are floats (0.1f is not 0.1).
bool near(double a, double b) {
    return std::fabs(a - b) < 1e-6;
}

std::string num(double v, const char* format = "%.3f") {
    return formatNumber(format, v);
}

std::string percent(double share) {
    return formatNumber("%.1f", share * 100.0) + " %";
}

std::string mode(bool velocity) {
    return velocity ? "velocity" : "positions";
}

// The pooled row of a configuration.
const TrackingBenchRow* pooled(const std::vector<TrackingBenchRow>& rows, int rate, bool velocity,
                               double delay, double maxExtrapolation) {
    for (const TrackingBenchRow& r : rows) {
        if (r.path == "all" && r.config.rateHz == rate && r.config.velocity == velocity &&
            near(r.config.delay, delay) && near(r.config.maxExtrapolation, maxExtrapolation)) {
            return &r;
        }
    }
    return nullptr;
}

template <class Get>
std::vector<double> distinct(const std::vector<TrackingBenchRow>& rows, Get get) {
    std::set<double> values;
    for (const TrackingBenchRow& r : rows) {
        values.insert(get(r));
    }
    return std::vector<double>(values.begin(), values.end());
}

// The extrapolation limit of the rows closest to `wanted` (the default, when the run has it).
double closest(const std::vector<double>& values, double wanted) {
    double best = values.empty() ? wanted : values.front();
    for (double v : values) {
        best = std::fabs(v - wanted) < std::fabs(best - wanted) ? v : best;
    }
    return best;
}

constexpr double kFewExtrapolated = 0.05; // "interpolates": under this share extrapolated
constexpr double kOutageSlack = 1.1;      // "bridges the outage": within 10 % of the best

// The smallest delay at which every rate from `minRate` (both kinds of sender) extrapolates
// fewer than kFewExtrapolated of its frames; NAN when none does.
double interpolatingDelay(const std::vector<TrackingBenchRow>& rows,
                          const std::vector<double>& rates, const std::vector<double>& delays,
                          const std::vector<double>& modes, double limit, double minRate) {
    for (double d : delays) {
        bool all = true, any = false;
        for (double rate : rates) {
            for (double m : modes) {
                const TrackingBenchRow* r = pooled(rows, int(rate), m > 0.5, d, limit);
                if (r && rate >= minRate) {
                    any = true;
                    all = all && r->stats.extrapolatedShare < kFewExtrapolated;
                }
            }
        }
        if (any && all) {
            return d;
        }
    }
    return NAN;
}

// What the rows say about the defaults, worked out from them.
std::string supported(const std::vector<TrackingBenchRow>& rows, const TrackingBenchInfo& info,
                      const std::vector<double>& rates, const std::vector<double>& delays,
                      const std::vector<double>& limits, const std::vector<double>& modes) {
    const double limit = closest(limits, info.defaultMaxExtrapolation);
    std::ostringstream out;
    out << "\n## What the numbers support\n\n";
    const double slowest = rates.empty() ? 0.0 : rates.front();
    const double all = interpolatingDelay(rows, rates, delays, modes, limit, slowest);
    const double fast = interpolatingDelay(rows, rates, delays, modes, limit, 20.0);
    auto costAt = [&](double d) { // mean error at now over every rate and mode at delay d
        double sum = 0.0;
        int n = 0;
        for (double rate : rates) {
            for (double m : modes) {
                if (const TrackingBenchRow* r = pooled(rows, int(rate), m > 0.5, d, limit)) {
                    sum += r->stats.meanErrorNow;
                    ++n;
                }
            }
        }
        return n ? sum / n : NAN;
    };
    if (std::isfinite(all)) {
        out << "- **tracking.delay**: the smallest delay at which every rate from " << int(slowest)
            << " Hz extrapolates fewer than " << num(kFewExtrapolated * 100, "%.0f")
            << " % of frames is **" << num(all, "%g") << " s**";
        if (std::isfinite(fast) && fast < all) {
            out << " (" << num(fast, "%g") << " s from 20 Hz up)";
        }
        out << ": below it the marker is mostly guessed ahead of the newest sample and the "
               "error at the shown time is several times larger. What it costs: the marker is "
               "shown where the object was "
            << num(all, "%g") << " s ago, on these paths " << num(costAt(all), "%.2f")
            << " m behind on average";
        if (std::isfinite(fast) && fast < all) {
            out << " (" << num(costAt(fast), "%.2f") << " m at " << num(fast, "%g") << " s)";
        }
        out << ". The default is " << num(info.defaultDelay, "%g") << " s"
            << (near(all, info.defaultDelay) ? ", which this supports" : "") << ".\n";
    }
    // The extrapolation limit: the shortest within kOutageSlack of the best across the outage.
    double best = INFINITY;
    std::vector<std::pair<double, double>> worst; // limit, the worst outage error of any rate
    const double delay = closest(delays, info.defaultDelay);
    for (double l : limits) {
        double w = 0.0;
        for (double rate : rates) {
            for (double m : modes) {
                if (const TrackingBenchRow* r = pooled(rows, int(rate), m > 0.5, delay, l)) {
                    w = std::max(w, r->stats.outageMaxError);
                }
            }
        }
        worst.push_back({l, w});
        best = std::min(best, w);
    }
    for (const auto& [l, w] : worst) {
        if (w <= best * kOutageSlack) {
            out << "- **tracking.maxExtrapolation**: the shortest limit that bridges the "
                << num(TrackingBench::kOutageSeconds, "%g")
                << " s outage (its worst error within 10 % of the best limit's) is **"
                << num(l, "%g") << " s**: worst error across the outage " << num(w, "%.2f")
                << " m, against " << num(worst.front().second, "%.2f") << " m at "
                << num(worst.front().first, "%g")
                << " s, where the marker stops while the car drives on and then glides back. A "
                   "longer limit measures the same here and keeps an object that stopped "
                   "being sent driving on for longer. The default is "
                << num(info.defaultMaxExtrapolation, "%g") << " s"
                << (near(l, info.defaultMaxExtrapolation) ? ", which this supports" : "") << ".\n";
            break;
        }
    }
    // Senders: velocities against positions only, at the default delay and limit.
    const TrackingBenchRow* p = pooled(rows, int(slowest), false, delay, limit);
    const TrackingBenchRow* v = pooled(rows, int(slowest), true, delay, limit);
    if (p && v) {
        out << "- **senders**: at " << int(slowest)
            << " Hz a sender that sends velocities gets a marker whose acceleration stays near "
               "the path's own (p99 "
            << num(v->stats.p99Acceleration, "%.1f") << " m/s^2 against "
            << num(p->stats.p99Acceleration, "%.1f")
            << " m/s^2 for positions only, whose straight segments bend at every sample) and "
               "p99 error "
            << num(v->stats.p99Error * 100, "%.1f") << " cm against "
            << num(p->stats.p99Error * 100, "%.1f") << " cm.\n";
    }
    double offsetStep = 0.0;
    for (const TrackingBenchRow& r : rows) {
        offsetStep = std::max(offsetStep, r.stats.maxOffsetStep);
    }
    out << "- **the clock offset**: the largest frame-to-frame change of the offset the frames "
           "were shown with, in any row, is "
        << num(offsetStep * 1e3, "%.3f")
        << " ms: the estimate steps by milliseconds when a less-delayed message comes, and the "
           "shown offset takes such steps up at 1 % of the time that passes (0.17 ms a frame "
           "at 60 fps), so they do not jolt the markers.\n";
    return out.str();
}

} // namespace

std::string trackingCsv(const std::vector<TrackingBenchRow>& rows) {
    std::ostringstream out;
    out << "name,path,rate_hz,velocity,delay_s,max_extrapolation_s,messages,lost,frames,"
           "mean_error_m,p99_error_m,max_error_m,mean_error_now_m,p99_error_now_m,"
           "extrapolated_share,p99_acceleration_m_s2,max_acceleration_m_s2,outage_max_error_m,"
           "outage_max_jump_m,offset_max_step_ms\n";
    for (const TrackingBenchRow& r : rows) {
        const TrackingBenchStats& s = r.stats;
        out << '"' << r.config.name << ", " << r.path << "\"," << r.path << ',' << r.config.rateHz
            << ',' << (r.config.velocity ? 1 : 0) << ',' << num(r.config.delay) << ','
            << num(r.config.maxExtrapolation) << ',' << r.messages << ',' << r.lost << ','
            << s.frames << ',' << num(s.meanError, "%.5f") << ',' << num(s.p99Error, "%.5f") << ','
            << num(s.maxError, "%.5f") << ',' << num(s.meanErrorNow, "%.5f") << ','
            << num(s.p99ErrorNow, "%.5f") << ',' << num(s.extrapolatedShare, "%.5f") << ','
            << num(s.p99Acceleration, "%.3f") << ',' << num(s.maxAcceleration, "%.3f") << ','
            << num(s.outageMaxError, "%.4f") << ',' << num(s.outageMaxJump, "%.4f") << ','
            << num(s.maxOffsetStep * 1e3, "%.3f") << '\n';
    }
    return out.str();
}

std::string trackingMarkdown(const std::vector<TrackingBenchRow>& rows,
                             const TrackingBenchInfo& info) {
    const std::vector<double> rates =
        distinct(rows, [](const TrackingBenchRow& r) { return double(r.config.rateHz); });
    const std::vector<double> delays =
        distinct(rows, [](const TrackingBenchRow& r) { return r.config.delay; });
    const std::vector<double> limits =
        distinct(rows, [](const TrackingBenchRow& r) { return r.config.maxExtrapolation; });
    const std::vector<double> modes =
        distinct(rows, [](const TrackingBenchRow& r) { return r.config.velocity ? 1.0 : 0.0; });
    const double limit = closest(limits, info.defaultMaxExtrapolation);
    const double delay = closest(delays, info.defaultDelay);

    std::ostringstream out;
    out << "# Tracking: a timed feed shown at " << num(info.fps, "%.0f")
        << " fps against the truth\n\n"
        << "`cliphud bench tracking` (CPU only). Three paths whose truth is known analytically, "
           "each "
        << num(info.seconds, "%.0f") << " s:\n\n";
    for (const TrackingBenchPathInfo& p : info.paths) {
        out << "- **" << p.name << "**: " << p.description << " (its own largest acceleration, "
            << "measured as the shown marker's is: " << num(p.maxAcceleration, "%.1f")
            << " m/s^2)\n";
    }
    out << "\nA simulated sender (its clock at Unix time) samples each path at the row's rate, "
           "with velocities (the registry draws the Hermite curve) or positions only (straight "
           "lines between samples), over a network that delays each message by "
        << num(TrackingBench::kBaseLatency * 1e3, "%.0f")
        << " ms plus an exponential jitter of mean "
        << num(TrackingBench::kJitterMean * 1e3, "%.0f") << " ms (so some arrive out of order), "
        << "loses " << num(TrackingBench::kLoss * 100, "%.0f")
        << " % of them at random, and all of them for "
        << num(TrackingBench::kOutageSeconds, "%.0f")
        << " s from t = " << num(info.outageStart, "%.0f")
        << " s. The messages are written as a `--record-feed` recording and replayed through "
           "`TrackingSources` on the scene clock, as `cliphud render --feed file:` shows them "
           "(feed parsing, clock offset, registry, interpolation, correction fade). Seed "
        << info.seed << ". Frames before t = 1 s are not measured.\n\n"
        << "Columns (pooled over the three paths; outside the outage's window, which runs from "
           "its start to 2.5 s after its end in shown time):\n\n"
        << "- **error at shown time**: the shown position against the truth at the sender time "
           "shown (now - clock offset - delay): what interpolation and extrapolation get wrong. "
           "Mean, 99th percentile, max, metres.\n"
        << "- **error at now**: against the truth at the sender's now: what the delay costs on "
           "top (about speed x delay). Mean, metres.\n"
        << "- **extrapolated**: the share of frames shown past the newest sample that had "
           "arrived.\n"
        << "- **acceleration**: the shown marker's, the second difference of its position "
           "times fps^2, p99 and max, m/s^2: a smooth marker stays near the paths' own "
           "(above); a jump of d metres in one frame shows as d x "
        << num(info.fps * info.fps, "%.0f")
        << " m/s^2. The shown position is a float: at 600 m "
           "from the origin its resolution alone is worth about 0.2 m/s^2.\n"
        << "- **clock offset: largest step**: the largest change, from one frame to the next, "
           "of the sender's clock offset the frame was shown with (a step of d ms at 20 m/s "
           "moves the marker 2 d cm in one frame). The estimate itself steps when a message "
           "less delayed than any before arrives (mostly in the first seconds) and when the "
           "least-delayed one leaves its 10 s window; the shown offset follows it at 1 %.\n"
        << "- **outage**: inside its window, the largest error at shown time, and the largest "
           "step a frame makes beyond the truth's own step between the two shown times (a "
           "jump), metres.\n\n";

    out << "## The delay against the feed's rate (tracking.maxExtrapolation " << num(limit, "%g")
        << ")\n\n"
        << "| rate | sent | delay s | error at shown time: mean / p99 / max m | error at now: mean "
           "m "
           "| extrapolated | acceleration p99 / max m/s^2 | clock offset: largest step ms |\n"
        << "|---:|---|---:|---|---:|---:|---|---:|\n";
    for (double rate : rates) {
        for (double m : modes) {
            for (double d : delays) {
                const TrackingBenchRow* r = pooled(rows, int(rate), m > 0.5, d, limit);
                if (!r) {
                    continue;
                }
                const TrackingBenchStats& s = r->stats;
                const bool isDefault = near(d, info.defaultDelay);
                out << "| " << int(rate) << " Hz | " << mode(m > 0.5) << " | "
                    << (isDefault ? "**" : "") << num(d, "%g") << (isDefault ? "**" : "") << " | "
                    << num(s.meanError) << " / " << num(s.p99Error) << " / " << num(s.maxError)
                    << " | " << num(s.meanErrorNow, "%.2f") << " | " << percent(s.extrapolatedShare)
                    << " | " << num(s.p99Acceleration, "%.1f") << " / "
                    << num(s.maxAcceleration, "%.1f") << " | " << num(s.maxOffsetStep * 1e3, "%.2f")
                    << " |\n";
            }
        }
    }

    out << "\n## The extrapolation limit across the outage (tracking.delay " << num(delay, "%g")
        << ")\n\n"
        << "| rate | sent | maxExtrapolation s | outage: max error m | outage: max jump m | "
           "elsewhere: max error m |\n"
        << "|---:|---|---:|---:|---:|---:|\n";
    for (double rate : rates) {
        for (double m : modes) {
            for (double l : limits) {
                const TrackingBenchRow* r = pooled(rows, int(rate), m > 0.5, delay, l);
                if (!r) {
                    continue;
                }
                const bool isDefault = near(l, info.defaultMaxExtrapolation);
                out << "| " << int(rate) << " Hz | " << mode(m > 0.5) << " | "
                    << (isDefault ? "**" : "") << num(l, "%g") << (isDefault ? "**" : "") << " | "
                    << num(r->stats.outageMaxError, "%.2f") << " | "
                    << num(r->stats.outageMaxJump, "%.3f") << " | "
                    << num(r->stats.maxError, "%.3f") << " |\n";
            }
        }
    }
    out << supported(rows, info, rates, delays, limits, modes);
    return out.str();
}

std::string trackingGnuplot(const std::vector<TrackingBenchRow>& rows,
                            const TrackingBenchInfo& info, const std::string& pngName) {
    const std::vector<double> rates =
        distinct(rows, [](const TrackingBenchRow& r) { return double(r.config.rateHz); });
    const std::vector<double> delays =
        distinct(rows, [](const TrackingBenchRow& r) { return r.config.delay; });
    const std::vector<double> limits =
        distinct(rows, [](const TrackingBenchRow& r) { return r.config.maxExtrapolation; });
    const double limit = closest(limits, info.defaultMaxExtrapolation);
    std::ostringstream gp;
    gp << "# Drawn by `cliphud bench tracking`: run `gnuplot tracking.gp` in this folder.\n"
       << "set terminal pngcairo size 1200,520 font 'Sans,11'\n"
       << "set output '" << pngName << "'\n"
       << "set multiplot layout 1,2 title \"Timed feed at " << num(info.fps, "%.0f")
       << " fps, positions only, maxExtrapolation " << num(limit, "%g")
       << " s (jitter, 2 % loss)\" noenhanced\n"
       << "set grid\nset key right top noenhanced\nset logscale y\n"
       << "set xlabel 'tracking.delay, s'\n";
    for (double rate : rates) {
        gp << "$r" << int(rate) << " << EOD\n";
        for (double d : delays) {
            if (const TrackingBenchRow* r = pooled(rows, int(rate), false, d, limit)) {
                gp << num(d, "%.3f") << ' ' << num(std::max(r->stats.p99Error, 1e-4), "%.5f") << ' '
                   << num(std::max(r->stats.meanErrorNow, 1e-4), "%.5f") << ' '
                   << num(std::max(r->stats.p99Acceleration, 1e-2), "%.3f") << '\n';
            }
        }
        gp << "EOD\n";
    }
    auto plot = [&](int column, const std::string& ylabel, const std::string& title) {
        gp << "set ylabel '" << ylabel << "'\nset title '" << title << "'\nplot ";
        for (std::size_t i = 0; i < rates.size(); ++i) {
            gp << (i ? ", \\\n     " : "") << "$r" << int(rates[i]) << " using 1:" << column
               << " with linespoints lw 2 pt 7 title '" << int(rates[i]) << " Hz'";
        }
        gp << "\n";
    };
    plot(2, "p99 error at the shown time, m (log)", "interpolation / extrapolation error");
    plot(4, "p99 acceleration of the shown marker, m/s^2 (log)", "smoothness");
    gp << "unset multiplot\n";
    return gp.str();
}

} // namespace cliphud
