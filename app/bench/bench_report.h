#pragma once
// Writes what `cliphud bench ssr` measured: a CSV with every column, a markdown table, and a
// gnuplot script (data inline) that plots accuracy against time with the Pareto front marked;
// the PNG is drawn when gnuplot is installed (Debian: gnuplot-nox), otherwise the script is left
// for another machine and the caller says so.
//
// Contract: files are written whole to a temporary name and renamed, so an interrupted run never
// leaves a file that looks complete; a write failure throws std::runtime_error naming the file.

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

// "EGL device 0 | NVIDIA H100 ... | OpenGL ..." -> "NVIDIA H100 ...": the renderer, for a title.
std::string rendererName(const std::string& device);

// Writes text to path atomically (path.partial, then rename).
void writeTextFile(const std::string& path, const std::string& text);

// Runs gnuplot on dir/script in dir; false when gnuplot is not installed or fails.
bool runGnuplot(const std::string& dir, const std::string& script);

} // namespace cliphud
