#include "app/bench/frame_report.h"

#include "app/bench/report_files.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace cliphud {
namespace {

std::string passList(const FrameBenchRow& r, const char* equals, const char* separator) {
    std::string s;
    for (const auto& [name, ms] : r.passMs) {
        s += (s.empty() ? "" : separator) + name + equals + formatNumber("%.3f", ms);
    }
    return s;
}

double mib(std::size_t bytes) {
    return double(bytes) / (1024.0 * 1024.0);
}

// The passes that take the most time over all rows, at most `count`; the rest is "other".
std::vector<std::string> leadingPasses(const std::vector<FrameBenchRow>& rows, std::size_t count) {
    std::vector<std::pair<std::string, double>> totals;
    for (const FrameBenchRow& r : rows) {
        for (const auto& [name, ms] : r.passMs) {
            auto it = std::find_if(totals.begin(), totals.end(),
                                   [&](const auto& t) { return t.first == name; });
            if (it == totals.end()) {
                totals.push_back({name, 0.0});
                it = totals.end() - 1;
            }
            it->second += ms / std::max(r.frameMs, 1e-9); // each row's share, so sizes weigh alike
        }
    }
    std::stable_sort(totals.begin(), totals.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    std::vector<std::string> names;
    for (std::size_t i = 0; i < totals.size() && i < count; ++i) {
        names.push_back(totals[i].first);
    }
    return names;
}

double passMs(const FrameBenchRow& r, const std::string& name) {
    for (const auto& [n, ms] : r.passMs) {
        if (n == name) {
            return ms;
        }
    }
    return 0.0;
}

const FrameBenchRow* find(const std::vector<FrameBenchRow>& rows, const std::string& scene, int w,
                          int h, int objects, int msaa) {
    for (const FrameBenchRow& r : rows) {
        const FrameBenchConfig& c = r.config;
        if (c.scene == scene && c.width == w && c.height == h && c.objects == objects &&
            c.msaa == msaa) {
            return &r;
        }
    }
    return nullptr;
}

} // namespace

std::string frameCsv(const std::vector<FrameBenchRow>& rows) {
    std::ostringstream out;
    out << "name,scene,width,height,objects,tracked,msaa,frame_ms,cpu_ms,ssr_ms,hud_ms,"
           "target_mib,triangles,pass_ms\n";
    for (const FrameBenchRow& r : rows) {
        const FrameBenchConfig& c = r.config;
        out << '"' << c.name() << "\"," << c.scene << ',' << c.width << ',' << c.height << ','
            << c.objects << ',' << r.tracked << ',' << c.msaa << ','
            << formatNumber("%.4f", r.frameMs) << ',' << formatNumber("%.4f", r.cpuMs) << ','
            << formatNumber("%.4f", r.passesMatching(ssrPass)) << ','
            << formatNumber("%.4f", r.passesMatching(hudPass)) << ','
            << formatNumber("%.1f", mib(r.targetBytes)) << ',' << r.triangles << ",\""
            << passList(r, "=", ";") << "\"\n";
    }
    return out.str();
}

std::string frameMarkdown(const std::vector<FrameBenchRow>& rows, const FrameBenchInfo& info) {
    std::ostringstream out;
    out << "The whole frame on the road scenes along their drives, median of " << info.timedFrames
        << " timed frames (of " << info.frames << ")\n\n"
        << "device: " << info.device << "  \nclock: " << info.clock << "\n\n"
        << "| configuration | tracked | frame ms | CPU ms | SSR ms | HUD ms | targets MiB | "
           "triangles |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const FrameBenchRow& r : rows) {
        out << "| " << r.config.name() << " | " << r.tracked << " | "
            << formatNumber("%.3f", r.frameMs) << " | " << formatNumber("%.3f", r.cpuMs) << " | "
            << formatNumber("%.3f", r.passesMatching(ssrPass)) << " | "
            << formatNumber("%.3f", r.passesMatching(hudPass)) << " | "
            << formatNumber("%.0f", mib(r.targetBytes)) << " | " << r.triangles << " |\n";
    }
    out << "\nframe: the sum of the frame's pass times on the clock above; CPU: the main "
           "thread's CPU time for the frame (scene clock, tracked objects, HUD layout, "
           "recording the passes); SSR: hiz-build and ssr-*; HUD: overlay-occlusion and "
           "overlay; triangles: those the camera's view drew.\n\nWhere the time goes (median ms of "
           "each pass):\n\n"
        << "| configuration | passes |\n|---|---|\n";
    for (const FrameBenchRow& r : rows) {
        out << "| " << r.config.name() << " | " << passList(r, " ", ", ") << " |\n";
    }
    return out.str();
}

std::string frameGoals(const std::vector<FrameBenchRow>& rows, const FrameBenchInfo& info) {
    std::string out = "\nGoals on a GPU (times are only meaningful with clock gl-timer-query; "
                      "this run: " +
                      info.clock + "):\n";
    char line[256];
    struct Goal {
        int w, h;
        double frame, ssr;
    };
    for (const Goal& g : {Goal{1920, 1080, 1.0, 0.1}, Goal{3840, 2160, 3.0, 0.35}}) {
        const FrameBenchRow* r = find(rows, "day", g.w, g.h, 1000, 1);
        if (!r) {
            std::snprintf(line, sizeof line,
                          "- day %dx%d, 1000 objects, msaa 1: not measured in this run\n", g.w,
                          g.h);
            out += line;
            continue;
        }
        std::snprintf(line, sizeof line,
                      "- %s: frame %.3f ms (goal <= %.1f), SSR %.3f ms (goal <= %.2f), HUD "
                      "%.3f ms (goal <= 0.1)\n",
                      r->config.name().c_str(), r->frameMs, g.frame, r->passesMatching(ssrPass),
                      g.ssr, r->passesMatching(hudPass));
        out += line;
    }
    return out;
}

std::string frameGnuplot(const std::vector<FrameBenchRow>& rows, const FrameBenchInfo& info,
                         const std::string& pngName) {
    const std::vector<std::string> passes = leadingPasses(rows, 7);
    std::ostringstream gp;
    gp << "# Drawn by `cliphud bench frame`: run `gnuplot frame.gp` in this folder.\n"
       << "set terminal pngcairo size 1300," << 200 + 26 * int(rows.size()) << " font 'Sans,10'\n"
       << "set output '" << pngName << "'\n"
       << "set title \"Where the frame's time goes, " << deviceRenderer(info.device) << ", "
       << info.clock << "\" noenhanced\n"
       << "set xlabel 'ms per frame (the seven passes that take the most, then the rest)'\n"
       << "set key outside right top noenhanced\nset grid x\nset xrange [0:*]\n"
       << "set yrange [" << double(rows.size()) - 0.4 << ":-0.6]\n"
       << "set style fill solid 0.85 border -1\n";
    gp << "set ytics (";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        gp << (i ? ", " : "") << '"' << rows[i].config.name() << "\" " << i;
    }
    gp << ") noenhanced font ',8'\n";
    // One data block per pass: each row's segment, from where the passes before it ended.
    std::vector<double> start(rows.size(), 0.0);
    for (std::size_t p = 0; p <= passes.size(); ++p) {
        gp << "$p" << p << " << EOD\n";
        for (std::size_t i = 0; i < rows.size(); ++i) {
            double ms = 0.0;
            if (p < passes.size()) {
                ms = passMs(rows[i], passes[p]);
            } else {
                for (const auto& [name, v] : rows[i].passMs) {
                    ms += std::find(passes.begin(), passes.end(), name) == passes.end() ? v : 0.0;
                }
            }
            gp << i << ' ' << formatNumber("%.5f", start[i]) << ' '
               << formatNumber("%.5f", start[i] + ms) << '\n';
            start[i] += ms;
        }
        gp << "EOD\n";
    }
    gp << "plot ";
    for (std::size_t p = 0; p <= passes.size(); ++p) {
        gp << (p ? ", \\\n     " : "") << "$p" << p
           << " using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title '"
           << (p < passes.size() ? passes[p] : std::string("other passes")) << "'";
    }
    gp << "\n";
    return gp.str();
}

} // namespace cliphud
