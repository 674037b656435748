#pragma once
// Writes what `cliphud bench shadows` measured, as bench_report.h does for `bench ssr`: a CSV
// with every column, a markdown table (with the machine, the clock, the image size and how the
// reference was made, the default row marked), and a gnuplot script (data inline) plotting the
// mean error against the shadow passes' time with the Pareto front marked.

#include "app/bench/shadow_bench.h"

#include <string>
#include <vector>

namespace cliphud {

struct ShadowBenchInfo {
    std::string device;
    std::string clock;
    int width = 0;
    int height = 0;
    int frames = 0;
    double comparedPixels = 0.0; // per frame, mean
    double referenceSeconds = 0.0;
    ShadowBenchConfig defaults; // the settings' defaults, marked in the table
};

std::string shadowCsv(const std::vector<ShadowBenchRow>& rows);
std::string shadowMarkdown(const std::vector<ShadowBenchRow>& rows, const ShadowBenchInfo& info);
std::string shadowGnuplot(const std::vector<ShadowBenchRow>& rows, const ShadowBenchInfo& info,
                          const std::string& pngName);

} // namespace cliphud
