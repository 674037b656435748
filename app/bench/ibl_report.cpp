#include "app/bench/ibl_report.h"

#include "app/bench/bench_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace cliphud {
namespace {

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string percent(double logError) {
    return format("%.2f", 100.0 * logError);
}

std::string mib(std::size_t bytes) {
    return format("%.2f", double(bytes) / (1024.0 * 1024.0));
}

} // namespace

std::string iblCsv(const std::vector<IblBenchRow>& rows, const IblBenchInfo& info) {
    std::ostringstream out;
    out << "name,environment,specular_samples,face_size,mip_count,irradiance,prefilter_ms,bytes,"
           "specular_log_rmse,specular_max_rel,irradiance_log_rmse,irradiance_max_rel,pareto";
    for (double r : info.roughness) {
        out << ",specular_log_rmse_r" << format("%.4f", r);
    }
    out << '\n';
    for (const IblBenchRow& r : rows) {
        const PrefilterKnobs& k = r.config.knobs;
        out << '"' << r.config.name() << "\"," << r.config.environment << ',' << k.specularSamples
            << ',' << k.faceSize << ',' << k.mipCount << ','
            << (k.irradiance == IrradianceMethod::Sh ? "sh" : "map") << ','
            << format("%.3f", r.medianMs) << ',' << r.bytes << ','
            << format("%.5f", r.specularLogRmseAll) << ',' << format("%.4f", r.specularMaxRel)
            << ',' << format("%.5f", r.irradianceLogRmse) << ','
            << format("%.4f", r.irradianceMaxRel) << ',' << (r.pareto ? 1 : 0);
        for (double e : r.specularLogRmse) {
            out << ',' << format("%.5f", e);
        }
        out << '\n';
    }
    return out.str();
}

std::string iblMarkdown(const std::vector<IblBenchRow>& rows, const IblBenchInfo& info) {
    std::ostringstream out;
    const IblBenchSetup& s = info.setup;
    out << "Image-based lighting prefilter (env-prefilter) against a brute-force Monte Carlo "
           "reference, on "
        << info.device << ", clock " << info.clock << ".\n\n"
        << "Error at " << 6 * s.evalSize * s.evalSize << " directions (" << s.evalSize << "^2 a "
        << "face), in luminance, as log RMSE (the RMS of ln(prefiltered / reference), x100: "
           "about a percentage) and the largest relative error; specular at roughness ";
    for (std::size_t i = 0; i < info.roughness.size(); ++i) {
        out << (i ? ", " : "") << format("%.3g", info.roughness[i]);
    }
    out << " (looked up as the forward pass does, lod roughness * (mips - 1)), irradiance / pi "
           "over all directions. Reference: "
        << s.referenceSamples
        << " stratified samples per direction and quantity (GGX-distributed half vectors, "
           "n = v = r; cosine-weighted for irradiance), all from mip 0 of the unfiltered source "
           "cube (6x256^2). Time: the whole prefilter (source cube, radiance mips, irradiance), "
           "median of "
        << s.runs << " runs after one warm-up. Memory: the prefiltered textures.\n";
    for (std::size_t e = 0; e < info.environments.size(); ++e) {
        const std::string& env = info.environments[e];
        out << "\n#### " << env
            << (env == "sun" ? " (generated: a 3-degree disc of 4000, a checker window of 40 / "
                               "0.05, sky about 1, dark ground)"
                             : " (the built-in sky gradient)")
            << "\n\nReference noise (log RMSE of the reference itself): "
            << percent(info.referenceNoise[e]) << "; reference time "
            << format("%.0f", info.referenceMs[e]) << " ms.\n\n"
            << "| configuration | prefilter ms | MiB | specular log RMSE x100 | specular max rel | "
               "irradiance log RMSE x100 | irradiance max rel | by roughness (x100) | Pareto |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---|---|\n";
        for (const IblBenchRow& r : rows) {
            if (r.config.environment != env) {
                continue;
            }
            std::string levels;
            for (double v : r.specularLogRmse) {
                levels += (levels.empty() ? "" : " ") + percent(v);
            }
            const bool isDefault = r.config.knobs == info.defaults;
            out << "| " << (isDefault ? "**" : "") << r.config.name()
                << (isDefault ? "** (default)" : "") << " | " << format("%.2f", r.medianMs) << " | "
                << mib(r.bytes) << " | " << percent(r.specularLogRmseAll) << " | "
                << format("%.2f", r.specularMaxRel) << " | " << percent(r.irradianceLogRmse)
                << " | " << format("%.2f", r.irradianceMaxRel) << " | " << levels << " | "
                << (r.pareto ? "yes" : "") << " |\n";
        }
    }
    return out.str();
}

std::string iblGnuplot(const std::vector<IblBenchRow>& rows, const IblBenchInfo& info,
                       const std::string& pngName) {
    std::ostringstream gp;
    gp << "# Drawn by `cliphud bench ibl`: run `gnuplot ibl.gp` in this folder.\n"
       << "set terminal pngcairo size 1200,760 font 'Sans,11'\n"
       << "set output '" << pngName << "'\n"
       << "set title \"IBL prefilter: specular error against time, " << rendererName(info.device)
       << ", " << info.clock << "\" noenhanced\n"
       << "set xlabel 'prefilter time, ms (log scale)'\n"
       << "set ylabel 'specular log RMSE x100 vs Monte Carlo reference (log scale)'\n"
       << "set logscale xy\nset grid\nset key outside right top noenhanced\n";
    std::vector<std::string> plots;
    for (std::size_t e = 0; e < info.environments.size(); ++e) {
        const std::string& env = info.environments[e];
        gp << "$all" << e << " << EOD\n";
        std::vector<const IblBenchRow*> front;
        for (const IblBenchRow& r : rows) {
            if (r.config.environment == env) {
                gp << format("%.4f", std::max(r.medianMs, 1e-3)) << ' '
                   << format("%.4f", std::max(100.0 * r.specularLogRmseAll, 1e-3)) << '\n';
                if (r.pareto) {
                    front.push_back(&r);
                }
            }
        }
        gp << "EOD\n$front" << e << " << EOD\n";
        std::sort(front.begin(), front.end(), [](const IblBenchRow* a, const IblBenchRow* b) {
            return a->medianMs < b->medianMs;
        });
        for (const IblBenchRow* r : front) {
            const PrefilterKnobs& k = r->config.knobs;
            gp << format("%.4f", std::max(r->medianMs, 1e-3)) << ' '
               << format("%.4f", std::max(100.0 * r->specularLogRmseAll, 1e-3)) << " \""
               << k.specularSamples << "/" << k.faceSize << "/" << k.mipCount << "\"\n";
        }
        gp << "EOD\n";
        const std::string n = std::to_string(e);
        plots.push_back("$all" + n + " using 1:2 with points pt " + std::to_string(5 + 2 * e) +
                        " ps 1.4 title '" + env + "'");
        plots.push_back("$front" + n + " using 1:2 with linespoints lw 2 dt " +
                        std::to_string(1 + e) + " lc rgb 'black' pt 6 ps 2.2 title '" + env +
                        " Pareto front'");
        plots.push_back("$front" + n +
                        " using 1:2:3 with labels offset 0.8,0.8 left font ',8' notitle");
    }
    gp << "set label 1 'labels: samples/face/mips' at graph 0.02, graph 0.04 tc rgb 'grey30'\n"
       << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) {
        gp << (i ? ", \\\n     " : "") << plots[i];
    }
    gp << "\n";
    return gp.str();
}

} // namespace cliphud
