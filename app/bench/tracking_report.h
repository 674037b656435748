#pragma once
// Writes what `cliphud bench tracking` measured (tracking_bench.h): a CSV with every row (each
// path and the three pooled), a markdown report (what each column is, the delay against the
// feed rate at the default extrapolation limit, the extrapolation limit across the outage at
// the default delay, and which defaults the numbers support, worked out from them), and a
// gnuplot script (data inline) of the error against the delay per rate. Files as
// report_files.h writes them.

#include "app/bench/tracking_bench.h"

#include <string>
#include <vector>

namespace cliphud {

struct TrackingBenchInfo {
    double seconds = 0.0; // per path
    double fps = 0.0;
    double outageStart = 0.0;
    std::uint32_t seed = 0;
    double defaultDelay = 0.0; // tracking.delay's default
    double defaultMaxExtrapolation = 0.0;
    std::vector<TrackingBenchPathInfo> paths;
};

std::string trackingCsv(const std::vector<TrackingBenchRow>& rows);
std::string trackingMarkdown(const std::vector<TrackingBenchRow>& rows,
                             const TrackingBenchInfo& info);
std::string trackingGnuplot(const std::vector<TrackingBenchRow>& rows,
                            const TrackingBenchInfo& info, const std::string& pngName);

} // namespace cliphud
