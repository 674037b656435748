#include "app/bench/light_report.h"

#include "app/bench/report_files.h"
#include "app/bench/image_metrics.h"

#include <cstdio>
#include <sstream>

namespace cliphud {
namespace {

std::string kib(std::size_t bytes) {
    return formatNumber("%.1f", double(bytes) / 1024.0);
}

// The plain row of the same lamp count as `clustered`.
const LightBenchRow* plainOf(const std::vector<LightBenchRow>& rows, const LightBenchRow& c) {
    for (const LightBenchRow& r : rows) {
        if (!r.clustered && r.lamps == c.lamps) {
            return &r;
        }
    }
    return nullptr;
}

} // namespace

std::string lightsCsv(const std::vector<LightBenchRow>& rows) {
    std::ostringstream out;
    out << "lamps,lights,mode,light_cull_ran,frame_ms,forward_ms,light_cull_ms,light_bytes,"
           "cluster_bytes,max_relative_difference,psnr\n";
    for (const LightBenchRow& r : rows) {
        out << r.lamps << ',' << r.lamps + 1 << ',' << (r.clustered ? "clustered" : "plain") << ','
            << (r.cullRan ? 1 : 0) << ',' << formatNumber("%.3f", r.frameMs) << ','
            << formatNumber("%.3f", r.forwardMs) << ',' << formatNumber("%.3f", r.cullMs) << ','
            << r.lightBytes << ',' << r.clusterBytes << ','
            << formatNumber("%.3g", r.maxRelativeDifference) << ',' << formatNumber("%.2f", r.psnr)
            << '\n';
    }
    return out.str();
}

std::string lightsMarkdown(const std::vector<LightBenchRow>& rows, const LightBenchInfo& info) {
    std::ostringstream out;
    out << "Frame time against the number of lamps along a street at night (lamp road made in "
           "code: spot lights on the left, point lights on the right, 12 m apart on each side, "
           "range 24 m, and a dim sun), on "
        << info.device << ", clock " << info.clock << ", " << info.width << "x" << info.height
        << ", median of " << info.timedFrames
        << " frames of a drive along the road. Clustered: the light-cull compute pass (16x9 "
           "tiles x 24 depth slices) and each pixel shading only its cluster's lights; plain: "
           "every pixel loops over every light (the reference). Frame: the sum of the pass "
           "times. Difference: the clustered image against the plain one, the largest HDR "
           "difference relative to the brightest pixel, and PSNR of the 8-bit output ("
        << formatNumber("%.0f", kPsnrIdentical)
        << ": identical). Memory: the light buffer, and the cluster grid and index list. "
           "lights.clusterThreshold defaults to "
        << info.threshold << " point/spot lights.\n\n";
    out << "| lamps | clustered ms | plain ms | plain / clustered | light-cull ms | forward ms "
           "(clustered / plain) | light buffer KiB | cluster buffers KiB | max difference | "
           "PSNR dB |\n"
        << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const LightBenchRow& c : rows) {
        const LightBenchRow* p = c.clustered ? plainOf(rows, c) : nullptr;
        if (!p) {
            continue;
        }
        out << "| " << c.lamps << " | " << formatNumber("%.2f", c.frameMs) << " | "
            << formatNumber("%.2f", p->frameMs) << " | "
            << formatNumber("%.1f", c.frameMs > 0.0 ? p->frameMs / c.frameMs : 0.0) << " | "
            << formatNumber("%.2f", c.cullMs) << " | " << formatNumber("%.2f", c.forwardMs) << " / "
            << formatNumber("%.2f", p->forwardMs) << " | " << kib(c.lightBytes) << " | "
            << kib(c.clusterBytes) << " | " << formatNumber("%.2g", c.maxRelativeDifference)
            << " | " << formatNumber("%.1f", c.psnr) << " |\n";
    }
    return out.str();
}

std::string lightsGnuplot(const std::vector<LightBenchRow>& rows, const LightBenchInfo& info,
                          const std::string& pngName) {
    std::ostringstream gp;
    gp << "# Drawn by `cliphud bench lights`: run `gnuplot lights.gp` in this folder.\n"
       << "set terminal pngcairo size 1000,640 font 'Sans,11'\n"
       << "set output '" << pngName << "'\n"
       << "set title \"Frame time against lamps, " << deviceRenderer(info.device) << ", "
       << info.clock << ", " << info.width << "x" << info.height << "\" noenhanced\n"
       << "set xlabel 'lamps along the road (log scale)'\n"
       << "set ylabel 'frame time, ms (log scale)'\n"
       << "set logscale xy\nset grid\nset key left top noenhanced\n";
    for (const bool clustered : {true, false}) {
        gp << (clustered ? "$clustered" : "$plain") << " << EOD\n";
        for (const LightBenchRow& r : rows) {
            if (r.clustered == clustered) {
                gp << r.lamps << ' ' << formatNumber("%.4f", std::max(r.frameMs, 1e-3)) << ' '
                   << formatNumber("%.4f", std::max(r.cullMs, 1e-3)) << '\n';
            }
        }
        gp << "EOD\n";
    }
    gp << "plot $clustered using 1:2 with linespoints lw 2 pt 7 title 'clustered (light-cull "
          "+ forward + rest)', \\\n"
       << "     $plain using 1:2 with linespoints lw 2 pt 5 title 'plain loop over every "
          "light', \\\n"
       << "     $clustered using 1:3 with linespoints lw 1 dt 2 pt 6 title 'light-cull pass "
          "alone'\n";
    return gp.str();
}

} // namespace cliphud
