#include "app/bench/bench_report.h"

#include "app/bench/report_files.h"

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

// "hiz-build=0.050;ssr-trace=0.100": each pass's median ms.
std::string passList(const SsrBenchRow& r, const char* equals, const char* separator) {
    std::string s;
    for (const auto& [name, ms] : r.passMs) {
        s += (s.empty() ? "" : separator) + name + equals + formatNumber("%.3f", ms);
    }
    return s;
}

} // namespace

std::string ssrCsv(const std::vector<SsrBenchRow>& rows) {
    std::ostringstream out;
    out << "name,method,variant,steps,step_size,stride,thickness,ssr_ms,psnr_db,"
           "psnr_on_screen_db,psnr_hits_db,ssim,mean_error,coverage,fetches_per_pixel,"
           "still_flicker_p99,drive_change,drive_change_p99,pareto,pass_ms\n";
    for (const SsrBenchRow& r : rows) {
        const SsrBenchConfig& c = r.config;
        out << '"' << c.name << "\"," << settingWord(c.method) << ',' << c.variant << ',' << c.steps
            << ',' << c.stepSize << ',' << c.stride << ',' << c.thickness << ','
            << formatNumber("%.4f", r.medianMs) << ',' << formatNumber("%.2f", r.psnr) << ','
            << formatNumber("%.2f", r.psnrOnScreen) << ',' << formatNumber("%.2f", r.psnrHits)
            << ',' << formatNumber("%.4f", r.ssim) << ',' << formatNumber("%.3f", r.meanError)
            << ',' << formatNumber("%.4f", r.coverage) << ',' << formatNumber("%.1f", r.fetches)
            << ',' << formatNumber("%.5f", r.stillFlicker) << ','
            << formatNumber("%.5f", r.driveChange) << ',' << formatNumber("%.5f", r.driveChangeP99)
            << ',' << (r.pareto ? 1 : 0) << ",\"" << passList(r, "=", ";") << "\"\n";
    }
    return out.str();
}

std::string ssrMarkdown(const std::vector<SsrBenchRow>& rows, const BenchInfo& info) {
    std::ostringstream out;
    out << "SSR on the built-in road scene along the bench drive, " << info.width << "x"
        << info.height << ", median of " << info.timedFrames << " timed frames (of " << info.frames
        << ")\n\n"
        << "device: " << info.device << "  \nclock: " << info.clock << "  \n"
        << "reflective pixels per frame: " << formatNumber("%.0f", info.reflectivePixels)
        << ", of which the reflected object is on screen: "
        << formatNumber("%.0f", info.onScreenPixels) << "\n\n"
        << "| configuration | SSR ms | PSNR dB | PSNR dB, object on screen | PSNR dB, full hits | "
           "SSIM | coverage | depth fetches/px | still flicker p99 | drive change (p99) | Pareto "
           "|\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SsrBenchRow& r : rows) {
        const bool isDefault = r.config.name == info.defaultName;
        out << "| " << (isDefault ? "**" + r.config.name + "** (default)" : r.config.name) << " | "
            << formatNumber("%.3f", r.medianMs) << " | " << formatNumber("%.1f", r.psnr) << " | "
            << formatNumber("%.1f", r.psnrOnScreen) << " | " << formatNumber("%.1f", r.psnrHits)
            << " | " << formatNumber("%.3f", r.ssim) << " | "
            << formatNumber("%.0f%%", r.coverage * 100.0) << " | "
            << formatNumber("%.1f", r.fetches) << " | " << formatNumber("%.4f", r.stillFlicker)
            << " | " << formatNumber("%.4f", r.driveChange) << " ("
            << formatNumber("%.3f", r.driveChangeP99) << ") | " << (r.pareto ? "yes" : "")
            << " |\n";
    }
    out << "\nStill flicker: the camera held still for " << kStillFrames
        << " frames, the 99th percentile over reflective pixels of each pixel's standard "
           "deviation (colour 0..1). Drive change: along the drive, the mean (and 99th "
           "percentile) change of each reflective pixel from the frame before after following "
           "it back through its depth; the planar row's is the exact reflection's own.\n";
    out << "\nWhere the time goes (median ms of each pass):\n\n"
        << "| configuration | SSR ms | passes |\n|---|---|---|\n";
    for (const SsrBenchRow& r : rows) {
        out << "| " << r.config.name << " | " << formatNumber("%.3f", r.medianMs) << " | "
            << passList(r, " ", ", ") << " |\n";
    }
    return out.str();
}

std::string ssrGnuplot(const std::vector<SsrBenchRow>& rows, const BenchInfo& info,
                       const std::string& pngName) {
    std::ostringstream gp;
    gp << "# Drawn by `cliphud bench ssr`: run `gnuplot ssr.gp` in this folder.\n"
       << "set terminal pngcairo size 1200,760 font 'Sans,11'\n"
       << "set output '" << pngName << "'\n"
       << "set title \"SSR accuracy against time, " << info.width << "x" << info.height << ", "
       << deviceRenderer(info.device) << ", " << info.clock << "\" noenhanced\n"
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
        gp << "set arrow from " << formatNumber("%.5f", std::max(planar->medianMs, 1e-4))
           << ", graph 0 to " << formatNumber("%.5f", std::max(planar->medianMs, 1e-4))
           << ", graph 1 nohead dt 2 lw 2 lc rgb 'grey40'\n"
           << "set label 1 'planar reference (exact)' at "
           << formatNumber("%.5f", std::max(planar->medianMs, 1e-4))
           << ", graph 0.97 offset 0.5,0 left tc rgb 'grey30'\n";
    }
    int block = 0;
    std::vector<std::string> plots;
    for (const auto& [group, members] : byMethod) {
        gp << "$m" << block << " << EOD\n";
        for (const SsrBenchRow* r : members) {
            gp << formatNumber("%.5f", std::max(r->medianMs, 1e-4)) << ' '
               << formatNumber("%.3f", r->psnrOnScreen) << '\n';
        }
        gp << "EOD\n";
        plots.push_back("$m" + std::to_string(block) + " using 1:2 with points pt " +
                        std::to_string(5 + block) + " ps 1.4 title '" + group + "'");
        ++block;
    }
    gp << "$front << EOD\n";
    for (std::size_t i = 0; i < front.size(); ++i) {
        const SsrBenchRow* r = front[i];
        gp << formatNumber("%.5f", std::max(r->medianMs, 1e-4)) << ' '
           << formatNumber("%.3f", r->psnrOnScreen) << " \"" << r->config.name << "\"\n";
    }
    gp << "EOD\n";
    plots.push_back("$front using 1:2 with linespoints lw 2 lc rgb 'black' pt 6 ps 2.2 title "
                    "'Pareto front'");
    plots.push_back("$front using 1:2:3 with labels offset 0.8,0.8 left rotate by 25 font ',8' "
                    "notitle");
    for (const SsrBenchRow& r : rows) {
        if (r.config.name == info.defaultName) {
            gp << "set label 2 'default' at " << formatNumber("%.5f", std::max(r.medianMs, 1e-4))
               << ',' << formatNumber("%.3f", r.psnrOnScreen)
               << " offset 0,-1.2 center tc rgb 'red'\n";
        }
    }
    gp << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) {
        gp << (i ? ", \\\n     " : "") << plots[i];
    }
    gp << "\n";
    return gp.str();
}

} // namespace cliphud
