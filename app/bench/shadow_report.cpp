#include "app/bench/shadow_report.h"

#include "app/bench/report_files.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace cliphud {
namespace {

bool sameConfig(const ShadowBenchConfig& a, const ShadowBenchConfig& b) {
    return a.mapSize == b.mapSize && a.cascades == b.cascades && a.filter == b.filter;
}

} // namespace

std::string shadowCsv(const std::vector<ShadowBenchRow>& rows) {
    std::ostringstream out;
    out << "name,map_size,cascades,filter,shadow_ms,forward_ms,bytes,mean_error,wrong_share,"
           "pareto\n";
    for (const ShadowBenchRow& r : rows) {
        out << '"' << r.config.name() << "\"," << r.config.mapSize << ',' << r.config.cascades
            << ',' << r.config.filter << ',' << formatNumber("%.3f", r.medianMs) << ','
            << formatNumber("%.3f", r.forwardMs) << ',' << r.bytes << ','
            << formatNumber("%.5f", r.meanError) << ',' << formatNumber("%.5f", r.wrongShare) << ','
            << (r.pareto ? 1 : 0) << '\n';
    }
    return out.str();
}

std::string shadowMarkdown(const std::vector<ShadowBenchRow>& rows, const ShadowBenchInfo& info) {
    std::ostringstream out;
    out << "The sun's cascaded shadow maps against exact ray-cast shadows, on the dry road "
           "driven along the bench path, "
        << info.width << "x" << info.height << ", " << info.frames << " frames, on " << info.device
        << ", clock " << info.clock << ".\n\n"
        << "Error over the " << formatNumber("%.0f", info.comparedPixels)
        << " pixels a frame (mean) where the sun reaches a surface facing it: the shadow factor "
           "the frame shows (its colour with shadows over the same frame without, the sun the "
           "only light) against the reference's, the share of 64 stratified rays to the sun's disc "
           "(0.267 degrees in radius) that pass every triangle, cast on the CPU ("
        << formatNumber("%.1f", info.referenceSeconds)
        << " s for all frames). Mean error counts an edge softer or harder than the sun's "
           "penumbra; wrong pixels are those off by "
           "more than a half (acne, light leaks, blocky or missing shadows). Time: the shadow "
           "passes, and the forward pass that looks the maps up and filters them, medians over "
           "the frames after warm-up; the Pareto front is over their sum. Memory: the shadow "
           "maps.\n\n"
        << "| configuration | shadow ms | forward ms | MiB | mean error x100 | wrong pixels % | "
           "Pareto |\n"
        << "|---|---:|---:|---:|---:|---:|---|\n";
    for (const ShadowBenchRow& r : rows) {
        const bool isDefault = sameConfig(r.config, info.defaults);
        out << "| " << (isDefault ? "**" : "") << r.config.name()
            << (isDefault ? "** (default)" : "") << " | " << formatNumber("%.2f", r.medianMs)
            << " | " << formatNumber("%.2f", r.forwardMs) << " | "
            << formatNumber("%.1f", double(r.bytes) / (1024.0 * 1024.0)) << " | "
            << formatNumber("%.2f", 100.0 * r.meanError) << " | "
            << formatNumber("%.2f", 100.0 * r.wrongShare) << " | " << (r.pareto ? "yes" : "")
            << " |\n";
    }
    return out.str();
}

std::string shadowGnuplot(const std::vector<ShadowBenchRow>& rows, const ShadowBenchInfo& info,
                          const std::string& pngName) {
    std::ostringstream gp;
    gp << "# Drawn by `cliphud bench shadows`: run `gnuplot shadows.gp` in this folder.\n"
       << "set terminal pngcairo size 1200,760 font 'Sans,11'\n"
       << "set output '" << pngName << "'\n"
       << "set title \"Sun shadows: error against time, " << deviceRenderer(info.device) << ", "
       << info.clock << ", " << info.width << "x" << info.height << "\" noenhanced\n"
       << "set xlabel 'shadow passes + forward pass, ms (log scale)'\n"
       << "set ylabel 'mean error x100 vs ray-cast reference (log scale)'\n"
       << "set logscale xy\nset grid\nset key outside right top noenhanced\n";
    auto point = [](const ShadowBenchRow& r) {
        return formatNumber("%.4f", std::max(r.medianMs + r.forwardMs, 1e-3)) + ' ' +
               formatNumber("%.4f", std::max(100.0 * r.meanError, 1e-3));
    };
    std::vector<int> filters;
    for (const ShadowBenchRow& r : rows) {
        if (std::find(filters.begin(), filters.end(), r.config.filter) == filters.end()) {
            filters.push_back(r.config.filter);
        }
    }
    for (int filter : filters) {
        gp << "$filter" << filter << " << EOD\n";
        for (const ShadowBenchRow& r : rows) {
            if (r.config.filter == filter) {
                gp << point(r) << '\n';
            }
        }
        gp << "EOD\n";
    }
    std::vector<const ShadowBenchRow*> front;
    for (const ShadowBenchRow& r : rows) {
        if (r.pareto) {
            front.push_back(&r);
        }
    }
    std::sort(front.begin(), front.end(), [](const ShadowBenchRow* a, const ShadowBenchRow* b) {
        return a->medianMs + a->forwardMs < b->medianMs + b->forwardMs;
    });
    gp << "$front << EOD\n";
    for (const ShadowBenchRow* r : front) {
        gp << point(*r) << " \"" << r->config.mapSize << "/" << r->config.cascades << "/"
           << r->config.filter << "\"\n";
    }
    gp << "EOD\n"
       << "set label 1 'labels: map size/cascades/filter' at graph 0.02, graph 0.04 tc rgb "
          "'grey30'\n"
       << "plot ";
    int style = 5;
    for (int filter : filters) {
        gp << "$filter" << filter << " using 1:2 with points pt " << style
           << " ps 1.4 title 'filter " << filter << "', \\\n     ";
        style += 2;
    }
    gp << "$front using 1:2 with linespoints lw 2 lc rgb 'black' pt 6 ps 2.2 title 'Pareto "
          "front', \\\n"
       << "     $front using 1:2:3 with labels offset 0.8,0.8 left font ',8' notitle\n";
    return gp.str();
}

} // namespace cliphud
