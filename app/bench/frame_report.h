#pragma once
// Writes what `cliphud bench frame` measured (frame_bench.h): a CSV with every column (each
// pass's median in one field), a markdown table (frame, CPU, SSR and HUD time and memory per
// configuration, then where the time goes), the goals checked on the rows they name, and a
// gnuplot script (data inline) of stacked pass times per configuration. Files as
// report_files.h writes them.

#include "app/bench/frame_bench.h"

#include <string>
#include <vector>

namespace cliphud {

struct FrameBenchInfo {
    std::string device;
    std::string clock;
    int frames = 0;
    int timedFrames = 0;
};

std::string frameCsv(const std::vector<FrameBenchRow>& rows);
std::string frameMarkdown(const std::vector<FrameBenchRow>& rows, const FrameBenchInfo& info);
// The goals of a whole frame on a GPU, each with the row it was read from ("" when no row
// measured it): the day road with SSR, no MSAA and 1,000 objects at 1920x1080 and 3840x2160.
std::string frameGoals(const std::vector<FrameBenchRow>& rows, const FrameBenchInfo& info);
std::string frameGnuplot(const std::vector<FrameBenchRow>& rows, const FrameBenchInfo& info,
                         const std::string& pngName);

} // namespace cliphud
