#include "app/bench/report_files.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace cliphud {
namespace {

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

} // namespace

std::string formatNumber(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

std::string deviceRenderer(const std::string& device) {
    const std::size_t a = device.find(" | ");
    if (a == std::string::npos) {
        return device;
    }
    const std::size_t b = device.find(" | ", a + 3);
    return device.substr(a + 3, b == std::string::npos ? std::string::npos : b - a - 3);
}

void writeTextFile(const std::string& path, const std::string& text) {
    const std::string partial = path + ".partial";
    {
        std::ofstream out(partial, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            std::remove(partial.c_str());
            throw std::runtime_error(path + ": cannot write");
        }
    }
    std::error_code ec;
    std::filesystem::rename(partial, path, ec);
    if (ec) {
        std::remove(partial.c_str());
        throw std::runtime_error(path + ": cannot write (" + ec.message() + ")");
    }
}

bool runGnuplot(const std::string& dir, const std::string& script) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
        return false;
    }
    const std::string command = "cd " + shellQuote(dir) + " && gnuplot " + shellQuote(script);
    return std::system(command.c_str()) == 0;
}

void writeBenchReport(const std::string& dir, const std::string& stem, const std::string& csv,
                      const std::string& markdown, const std::string& gnuplot) {
    const std::filesystem::path d(dir);
    writeTextFile((d / (stem + ".csv")).string(), csv);
    writeTextFile((d / (stem + ".md")).string(), markdown);
    writeTextFile((d / (stem + ".gp")).string(), gnuplot);
    const char* s = stem.c_str();
    if (runGnuplot(dir, stem + ".gp")) {
        std::fprintf(stderr, "bench: wrote %s/%s.csv, %s.md, %s.gp and the plot %s.png\n",
                     dir.c_str(), s, s, s, s);
    } else {
        std::fprintf(stderr,
                     "bench: wrote %s/%s.csv, %s.md and %s.gp; gnuplot is not installed here, so "
                     "no plot: run `gnuplot %s.gp` in that folder where it is (Debian: apt "
                     "install gnuplot-nox)\n",
                     dir.c_str(), s, s, s, s);
    }
}

} // namespace cliphud
