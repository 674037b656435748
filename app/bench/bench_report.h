#pragma once
// Writes what `cliphud bench ssr` measured: a CSV with every column, a markdown table, and a
// gnuplot script (data inline) that plots accuracy against time with the Pareto front marked;
// report_files.h writes them.

#include "app/bench/ssr_bench.h"

#include <string>
#include <vector>

namespace cliphud {

struct BenchInfo {
    std::string device;
    std::string clock;
    int width = 0;
    int height = 0;
    int frames = 0;
    int timedFrames = 0;
    double reflectivePixels = 0.0; // per frame, mean
    double onScreenPixels = 0.0;
    std::string defaultName; // the row that matches the default settings, or empty
};

std::string ssrCsv(const std::vector<SsrBenchRow>& rows);
std::string ssrMarkdown(const std::vector<SsrBenchRow>& rows, const BenchInfo& info);
std::string ssrGnuplot(const std::vector<SsrBenchRow>& rows, const BenchInfo& info,
                       const std::string& pngName);

} // namespace cliphud
