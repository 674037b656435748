// `cliphud bench tracking`: how a timed feed is shown (tracking.delay, tracking.maxExtrapolation)
// against the feed's rate, on the CPU, against analytic vehicle paths (app/bench/tracking_bench.*
// measures, tracking_report.* writes); this file is its command line.

#include "app/bench/report_files.h"
#include "app/bench/tracking_bench.h"
#include "app/bench/tracking_report.h"
#include "app/cli/command_line.h"
#include "app/cli/progress_bar.h"
#include "app/commands/bench_selection.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "overlay/tracking_options.h"

#include <cstdio>
#include <filesystem>

namespace cliphud {

int runBenchTracking(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud bench tracking", "",
        "Measures how a timed feed is shown at 60 fps, on the CPU: three vehicle paths known\n"
        "analytically (S-curves with braking, lane changes, stop and go), sent at 10 to 100 Hz\n"
        "with or without velocities over a jittery, lossy network with a 1 s outage, replayed\n"
        "through the feed's registry for each tracking.delay and tracking.maxExtrapolation;\n"
        "the error against the truth, the frames extrapolated and the marker's smoothness.",
        {{"seconds", "N", "seconds of each path (default 24; the outage is after the middle)"},
         {"seed", "N", "the network's random seed (default 17)"},
         {"only", "TEXT", "run only configurations whose name contains TEXT (repeatable: any)"},
         {"out", "DIR",
          "where tracking.csv, tracking.md, tracking.gp and tracking.png go (default "
          "out/bench-tracking)"}},
        0);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    const int seconds = parseInt("seconds", cl.valueOr("seconds", "24"), 6, 3600);
    const int seed = parseInt("seed", cl.valueOr("seed", "17"), 0, 1 << 30);
    const std::vector<TrackingBenchConfig> configs =
        selectConfigurations(trackingBenchGrid(), cl.values("only"), "cliphud bench tracking",
                             [](const TrackingBenchConfig& c) { return c.name; });
    const std::string outDir = cl.valueOr("out", "out/bench-tracking");
    createOutputFolder(outDir);
    TrackingBench bench(double(seconds), std::uint32_t(seed),
                        std::filesystem::temp_directory_path().string());
    std::vector<TrackingBenchRow> rows;
    {
        ProgressBar progress(int(configs.size()), "bench tracking");
        for (const TrackingBenchConfig& c : configs) {
            for (const TrackingBenchRow& r : bench.run(c)) {
                rows.push_back(r);
            }
            char label[200];
            std::snprintf(label, sizeof label, "%s: p99 %.3f m", c.name.c_str(),
                          rows.back().stats.p99Error);
            progress.step(label);
        }
    }
    TrackingBenchInfo info;
    info.seconds = bench.seconds();
    info.fps = bench.fps();
    info.outageStart = bench.outageStart();
    info.seed = std::uint32_t(seed);
    info.defaultDelay = double(kTrackingDefaults.delay);
    info.defaultMaxExtrapolation = double(kTrackingDefaults.maxExtrapolation);
    info.paths = bench.paths();
    const std::string markdown = trackingMarkdown(rows, info);
    std::fputs(markdown.c_str(), stdout);
    writeBenchReport(outDir, "tracking", trackingCsv(rows), markdown,
                     trackingGnuplot(rows, info, "tracking.png"));
    return kExitOk;
}

} // namespace cliphud
