#include "app/bench/bench_report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace cliphud {
namespace {

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

// "hiz-build=0.050;ssr-trace=0.100": each pass's median ms.
std::string passList(const SsrBenchRow& r, const char* equals, const char* separator) {
    std::string s;
    for (const auto& [name, ms] : r.passMs) {
        s += (s.empty() ? "" : separator) + name + equals + format("%.3f", ms);
    }
    return s;
}

} // namespace

std::string ssrCsv(const std::vector<SsrBenchRow>& rows) {
    std::ostringstream out;
    out << "name,method,variant,steps,step_size,stride,thickness,ssr_ms,psnr_db,"
           "psnr_on_screen_db,psnr_hits_db,ssim,mean_error,coverage,fetches_per_pixel,pareto,"
           "pass_ms\n";
    for (const SsrBenchRow& r : rows) {
        const SsrBenchConfig& c = r.config;
        out << '"' << c.name << "\"," << settingWord(c.method) << ',' << c.variant << ',' << c.steps
            << ',' << c.stepSize << ',' << c.stride << ',' << c.thickness << ','
            << format("%.4f", r.medianMs) << ',' << format("%.2f", r.psnr) << ','
            << format("%.2f", r.psnrOnScreen) << ',' << format("%.2f", r.psnrHits) << ','
            << format("%.4f", r.ssim) << ',' << format("%.3f", r.meanError) << ','
            << format("%.4f", r.coverage) << ',' << format("%.1f", r.fetches) << ','
            << (r.pareto ? 1 : 0) << ",\"" << passList(r, "=", ";") << "\"\n";
    }
    return out.str();
}

std::string ssrMarkdown(const std::vector<SsrBenchRow>& rows, const BenchInfo& info) {
    std::ostringstream out;
    out << "SSR on the built-in road scene along the bench drive, " << info.width << "x"
        << info.height << ", median of " << info.timedFrames << " timed frames (of " << info.frames
        << ")\n\n"
        << "device: " << info.device << "  \nclock: " << info.clock << "  \n"
        << "reflective pixels per frame: " << format("%.0f", info.reflectivePixels)
        << ", of which the reflected object is on screen: " << format("%.0f", info.onScreenPixels)
        << "\n\n"
        << "| configuration | SSR ms | PSNR dB | PSNR dB, object on screen | PSNR dB, full hits | "
           "SSIM | coverage | depth fetches/px | Pareto |\n"
        << "|---|---|---|---|---|---|---|---|---|\n";
    for (const SsrBenchRow& r : rows) {
        const bool isDefault = r.config.name == info.defaultName;
        out << "| " << (isDefault ? "**" + r.config.name + "** (default)" : r.config.name) << " | "
            << format("%.3f", r.medianMs) << " | " << format("%.1f", r.psnr) << " | "
            << format("%.1f", r.psnrOnScreen) << " | " << format("%.1f", r.psnrHits) << " | "
            << format("%.3f", r.ssim) << " | " << format("%.0f%%", r.coverage * 100.0) << " | "
            << format("%.1f", r.fetches) << " | " << (r.pareto ? "yes" : "") << " |\n";
    }
    out << "\nWhere the time goes (median ms of each pass):\n\n"
        << "| configuration | SSR ms | passes |\n|---|---|---|\n";
    for (const SsrBenchRow& r : rows) {
        out << "| " << r.config.name << " | " << format("%.3f", r.medianMs) << " | "
            << passList(r, " ", ", ") << " |\n";
    }
    return out.str();
}

// "EGL device 0 | llvmpipe (LLVM 15.0.6, 256 bits) | OpenGL 4.5 ..." -> "llvmpipe (LLVM ...)".
static std::string shortDevice(const std::string& device) {
    const std::size_t a = device.find(" | ");
    if (a == std::string::npos) {
        return device;
    }
    const std::size_t b = device.find(" | ", a + 3);
    return device.substr(a + 3, b == std::string::npos ? std::string::npos : b - a - 3);
}

std::string ssrGnuplot(const std::vector<SsrBenchRow>& rows, const BenchInfo& info,
                       const std::string& pngName) {
    std::ostringstream gp;
    gp << "# Drawn by `cliphud bench ssr`: run `gnuplot ssr.gp` in this folder.\n"
       << "set terminal pngcairo size 1200,760 font 'Sans,11'\n"
       << "set output '" << pngName << "'\n"
       << "set title \"SSR accuracy against time, " << info.width << "x" << info.height << ", "
       << shortDevice(info.device) << ", " << info.clock << "\" noenhanced\n"
       << "set xlabel 'SSR passes per frame, ms (log scale)'\n"
       << "set ylabel 'PSNR vs planar reference, dB (reflected object on screen)'\n"
       << "set logscale x\nset grid\nset key outside right top noenhanced\n";
    std::map<std::string, std::vector<const SsrBenchRow*>> byMethod;
    std::vector<const SsrBenchRow*> front;
    const SsrBenchRow* planar = nullptr;
    for (const SsrBenchRow& r : rows) {
        if (r.config.method == SsrMethod::Planar) {
            planar = &r; // exact by definition: drawn as its cost, not as a point at 100 dB
            continue;
        }
        std::string group = settingWord(r.config.method);
        if (r.config.variant == "fragment") {
            group += " (fragment)";
        } else if (r.config.variant == "half") {
            group += " (half res)";
        } else if (!r.config.variant.empty()) {
            group += " (previous frame)";
        }
        byMethod[group].push_back(&r);
        if (r.pareto) {
            front.push_back(&r);
        }
    }
    std::sort(front.begin(), front.end(),
              [](const SsrBenchRow* a, const SsrBenchRow* b) { return a->medianMs < b->medianMs; });
    if (planar) {
        gp << "set arrow from " << format("%.5f", std::max(planar->medianMs, 1e-4))
           << ", graph 0 to " << format("%.5f", std::max(planar->medianMs, 1e-4))
           << ", graph 1 nohead dt 2 lw 2 lc rgb 'grey40'\n"
           << "set label 1 'planar reference (exact)' at "
           << format("%.5f", std::max(planar->medianMs, 1e-4))
           << ", graph 0.97 offset 0.5,0 left tc rgb 'grey30'\n";
    }
    int block = 0;
    std::vector<std::string> plots;
    for (const auto& [group, members] : byMethod) {
        gp << "$m" << block << " << EOD\n";
        for (const SsrBenchRow* r : members) {
            gp << format("%.5f", std::max(r->medianMs, 1e-4)) << ' '
               << format("%.3f", r->psnrOnScreen) << '\n';
        }
        gp << "EOD\n";
        plots.push_back("$m" + std::to_string(block) + " using 1:2 with points pt " +
                        std::to_string(5 + block) + " ps 1.4 title '" + group + "'");
        ++block;
    }
    gp << "$front << EOD\n";
    for (std::size_t i = 0; i < front.size(); ++i) {
        const SsrBenchRow* r = front[i];
        gp << format("%.5f", std::max(r->medianMs, 1e-4)) << ' ' << format("%.3f", r->psnrOnScreen)
           << " \"" << r->config.name << "\"\n";
    }
    gp << "EOD\n";
    plots.push_back("$front using 1:2 with linespoints lw 2 lc rgb 'black' pt 6 ps 2.2 title "
                    "'Pareto front'");
    plots.push_back("$front using 1:2:3 with labels offset 0.8,0.8 left rotate by 25 font ',8' "
                    "notitle");
    for (const SsrBenchRow& r : rows) {
        if (r.config.name == info.defaultName) {
            gp << "set label 2 'default' at " << format("%.5f", std::max(r.medianMs, 1e-4)) << ','
               << format("%.3f", r.psnrOnScreen) << " offset 0,-1.2 center tc rgb 'red'\n";
        }
    }
    gp << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) {
        gp << (i ? ", \\\n     " : "") << plots[i];
    }
    gp << "\n";
    return gp.str();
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

std::string rendererName(const std::string& device) {
    const std::size_t a = device.find(" | ");
    if (a == std::string::npos) {
        return device;
    }
    const std::size_t b = device.find(" | ", a + 3);
    return device.substr(a + 3, b == std::string::npos ? std::string::npos : b - a - 3);
}

} // namespace cliphud
