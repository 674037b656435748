#pragma once
// Writes what `cliphud bench lights` measured (light_bench.h): a CSV with every column, a
// markdown table (clustered against the plain loop at each lamp count), and a gnuplot script
// (data inline) of frame time against the number of lamps, log x. Files as report_files.h writes
// them.

#include "app/bench/light_bench.h"

#include <string>
#include <vector>

namespace cliphud {

struct LightBenchInfo {
    std::string device;
    std::string clock;
    int width = 0;
    int height = 0;
    int timedFrames = 0;
    int threshold = 0; // lights.clusterThreshold's default
};

std::string lightsCsv(const std::vector<LightBenchRow>& rows);
std::string lightsMarkdown(const std::vector<LightBenchRow>& rows, const LightBenchInfo& info);
std::string lightsGnuplot(const std::vector<LightBenchRow>& rows, const LightBenchInfo& info,
                          const std::string& pngName);

} // namespace cliphud
