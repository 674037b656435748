#pragma once
// Writes what `cliphud bench ibl` measured, as bench_report.h does for `bench ssr`: a CSV with
// every column, a markdown table per environment (with the machine, the clock and how the
// reference was made), and a gnuplot script (data inline) plotting specular error against
// prefilter time with each environment's Pareto front marked.

#include "app/bench/ibl_bench.h"

#include <string>
#include <vector>

namespace cliphud {

struct IblBenchInfo {
    std::string device;
    std::string clock;
    IblBenchSetup setup;
    std::vector<double> roughness;         // of each error column
    std::vector<std::string> environments; // in the order run
    std::vector<double> referenceNoise;    // per environment: log RMSE of the reference itself
    std::vector<double> referenceMs;       // per environment
    PrefilterKnobs defaults;               // the settings' defaults, marked in the table
};

std::string iblCsv(const std::vector<IblBenchRow>& rows, const IblBenchInfo& info);
std::string iblMarkdown(const std::vector<IblBenchRow>& rows, const IblBenchInfo& info);
std::string iblGnuplot(const std::vector<IblBenchRow>& rows, const IblBenchInfo& info,
                       const std::string& pngName);

} // namespace cliphud
