#pragma once
// What every `cliphud bench` report shares: numbers formatted for tables and plot data, the
// renderer's name for a plot's title, and the files written: each whole to a temporary name
// and then renamed (an interrupted run never leaves a file that looks complete; a write failure
// throws std::runtime_error naming the file), the plot drawn when gnuplot is installed (Debian:
// gnuplot-nox) and otherwise its script left for another machine, with a line saying which.

#include <string>

namespace cliphud {

// printf-style, one number: formatNumber("%.2f", 1.234) == "1.23".
std::string formatNumber(const char* format, double value);

// "EGL device 0 | llvmpipe (LLVM 15.0.6, 256 bits) | OpenGL 4.5 ..." -> "llvmpipe (LLVM ...)".
std::string deviceRenderer(const std::string& device);

// Writes text to path atomically (path.partial, then rename).
void writeTextFile(const std::string& path, const std::string& text);

// Runs gnuplot on dir/script in dir; false when gnuplot is not installed or fails.
bool runGnuplot(const std::string& dir, const std::string& script);

// dir/STEM.csv, STEM.md and STEM.gp (which draws STEM.png), then the plot, and one line on
// stderr naming what was written.
void writeBenchReport(const std::string& dir, const std::string& stem, const std::string& csv,
                      const std::string& markdown, const std::string& gnuplot);

} // namespace cliphud
