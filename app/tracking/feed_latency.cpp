#include "app/tracking/feed_latency.h"

#include <algorithm>
#include <cstdio>

namespace cliphud {

void FeedLatency::framePresented(double presented, const std::vector<double>& arrivals) {
    for (double a : arrivals) {
        const double s = std::max(0.0, presented - a);
        mMax = std::max(mMax, s);
        ++mCount;
        if (mSeconds.size() < kKept) {
            mSeconds.push_back(float(s));
        } else {
            mSeconds[mCount % kKept] = float(s); // past the cap, the newest replace in turn
        }
    }
}

double FeedLatency::quantileMs(double q) const {
    if (mSeconds.empty()) {
        return 0.0;
    }
    std::vector<float> sorted = mSeconds;
    const std::size_t k = std::min(sorted.size() - 1, std::size_t(q * double(sorted.size() - 1)));
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(k), sorted.end());
    return double(sorted[k]) * 1e3;
}

std::string FeedLatency::summary() const {
    if (mCount == 0) {
        return "";
    }
    char text[200];
    std::snprintf(text, sizeof text,
                  "latency from arrival to the presented frame: median %.1f ms, p99 %.1f ms, "
                  "max %.1f ms over %zu updates",
                  quantileMs(0.5), quantileMs(0.99), maxMs(), mCount);
    return text;
}

} // namespace cliphud
