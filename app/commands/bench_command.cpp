// `cliphud bench ssr`: what each reflection method's accuracy costs in time (app/bench/ has the
// measuring and the report); this file is the command line and the summary of the targets.

#include "app/bench/bench_report.h"
#include "app/bench/report_files.h"
#include "app/bench/pareto.h"
#include "app/bench/ssr_bench.h"
#include "app/cli/command_line.h"
#include "app/cli/progress_bar.h"
#include "app/cli/setting_overrides.h"
#include "app/commands/bench_selection.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "render/settings.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace cliphud {
namespace {

// The grid row whose SSR options are the defaults (base: the run's --set applied).
std::string defaultRowName(const std::vector<SsrBenchRow>& rows, const Settings& base) {
    const SsrOptions& d = base.options().ssr;
    for (const SsrBenchRow& r : rows) {
        Settings s = base;
        for (const std::string& assignment : r.config.settings()) {
            s.assign(assignment);
        }
        const SsrOptions& o = s.options().ssr;
        if (o.method == d.method && o.resolution == d.resolution && o.stage == d.stage &&
            o.source == d.source && o.maxSteps == d.maxSteps &&
            (d.method == SsrMethod::Dda ? o.stride == d.stride : o.stepSize == d.stepSize) &&
            o.thickness == d.thickness) {
            return r.config.name;
        }
    }
    return "";
}

// Fastest row of the given methods (full resolution, compute, current frame) reaching psnr.
const SsrBenchRow* fastestReaching(const std::vector<SsrBenchRow>& rows,
                                   std::initializer_list<SsrMethod> methods, double psnr) {
    const SsrBenchRow* best = nullptr;
    for (const SsrBenchRow& r : rows) {
        bool wanted = false;
        for (SsrMethod m : methods) {
            wanted = wanted || r.config.method == m;
        }
        if (wanted && r.config.variant.empty() && r.psnrOnScreen >= psnr &&
            (!best || r.medianMs < best->medianMs)) {
            best = &r;
        }
    }
    return best;
}

// The SSR time and accuracy targets, each as one line with the numbers behind it.
std::string targets(const std::vector<SsrBenchRow>& rows, const BenchInfo& info) {
    const SsrBenchRow* def = nullptr;
    const SsrBenchRow* planar = nullptr;
    for (const SsrBenchRow& r : rows) {
        def = r.config.name == info.defaultName ? &r : def;
        planar = r.config.method == SsrMethod::Planar ? &r : planar;
    }
    std::string out = "\nTargets (times are only meaningful with clock gl-timer-query):\n";
    char line[256];
    if (def) {
        std::snprintf(line, sizeof line, "- default %s: %.3f ms (target <= 0.25)\n",
                      def->config.name.c_str(), def->medianMs);
        out += line;
        std::snprintf(line, sizeof line,
                      "- default PSNR, object on screen: %.1f dB (target >= 30)\n",
                      def->psnrOnScreen);
        out += line;
        if (planar && planar->medianMs > 0.0) {
            std::snprintf(line, sizeof line, "- default / planar time: %.2f (target <= 0.25)\n",
                          def->medianMs / planar->medianMs);
            out += line;
        }
        std::snprintf(line, sizeof line,
                      "- default still-camera flicker p99: %.4f (target <= 0.002)\n",
                      def->stillFlicker);
        out += line;
        if (planar) {
            std::snprintf(line, sizeof line,
                          "- default drive change: %.4f, planar's own %.4f: %+.4f (target <= "
                          "+0.002)\n",
                          def->driveChange, planar->driveChange,
                          def->driveChange - planar->driveChange);
            out += line;
        }
    }
    // At equal PSNR: for each linear row, the fastest dda or hiz row at least as accurate.
    double bestRatio = std::numeric_limits<double>::infinity();
    std::string bestPair;
    for (const SsrBenchRow& r : rows) {
        if (r.config.method != SsrMethod::Linear || !r.config.variant.empty() ||
            r.medianMs <= 0.0) {
            continue;
        }
        const SsrBenchRow* lin = fastestReaching(rows, {SsrMethod::Linear}, r.psnrOnScreen);
        const SsrBenchRow* other =
            fastestReaching(rows, {SsrMethod::Dda, SsrMethod::HiZ}, r.psnrOnScreen);
        if (lin == &r && other && other->medianMs / r.medianMs < bestRatio) {
            bestRatio = other->medianMs / r.medianMs;
            bestPair = other->config.name + " vs " + r.config.name;
        }
    }
    if (!bestPair.empty()) {
        std::snprintf(line, sizeof line,
                      "- at equal PSNR, dda/hiz over linear time: %.2f (%s; target <= 0.5)\n",
                      bestRatio, bestPair.c_str());
        out += line;
    }
    return out;
}

} // namespace

int runBench(const std::vector<std::string>& args) {
    if (!args.empty() && args[0] == "ibl") {
        return runBenchIbl(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (!args.empty() && args[0] == "lights") {
        return runBenchLights(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (!args.empty() && args[0] == "shadows") {
        return runBenchShadows(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (!args.empty() && args[0] == "frame") {
        return runBenchFrame(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    if (!args.empty() && args[0] == "tracking") {
        return runBenchTracking(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    CommandLine cl(
        "cliphud bench", "[ssr|frame|ibl|lights|shadows|tracking]",
        "Measures what accuracy costs in time, headless. 'ssr': every reflection method\n"
        "and setting against the exact planar reference on the built-in road scene.\n"
        "'frame': the whole frame, every pass, on the road scenes or a scene file (bench\n"
        "frame --help). 'ibl': the environment prefilter's knobs against a Monte Carlo\n"
        "reference (bench ibl --help). 'lights': frame time against the number of lamps,\n"
        "clustered light culling against the plain loop over every light (bench lights\n"
        "--help). 'shadows': the sun's shadow maps against ray-cast shadows (bench shadows\n"
        "--help). 'tracking': a timed feed's delay and extrapolation against analytic\n"
        "vehicle paths, CPU only (bench tracking --help).",
        {{"size", "WxH", "image size (default 1920x1080)"},
         {"frames", "N", "frames per configuration, 3 of them warm-up (default 20)"},
         {"only", "TEXT", "run only configurations whose name contains TEXT (repeatable: any)"},
         {"set", "KEY=VALUE", "start every row from this setting (repeatable)"},
         {"out", "DIR", "where ssr.csv, ssr.md, ssr.gp and ssr.png go (default out/bench-ssr)"},
         {"images", "", "also write each row's last frame, reference and error to DIR/images"},
         {"json", "FILE", "also write the results as JSON"}},
        1);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    for (const char* other : {"frame", "ibl", "lights", "shadows", "tracking"}) {
        if (!cl.positionals().empty() && cl.positionals()[0] == other) {
            throw UsageError(std::string("cliphud bench: name '") + other +
                             "' before its options, which differ from ssr's (cliphud bench " +
                             other + " --help)");
        }
    }
    if (!cl.positionals().empty() && cl.positionals()[0] != "ssr") {
        throw UsageError(
            "cliphud bench: unknown benchmark '" + cl.positionals()[0] +
            "' (known: ssr, frame, ibl, lights, shadows, tracking; the projection benchmarks "
            "are tests/bench)");
    }
    Size size = parseSize("size", cl.valueOr("size", "1920x1080"));
    int frames = parseInt("frames", cl.valueOr("frames", "20"), 4, 100000);
    const std::vector<std::string> only = cl.values("only");
    const std::string outDir = cl.valueOr("out", "out/bench-ssr");
    const std::vector<SsrBenchConfig> configs = selectConfigurations(
        ssrBenchGrid(), only, "cliphud bench", [](const SsrBenchConfig& c) { return c.name; });
    createOutputFolder(outDir);
    Settings base;
    applySettingOverrides(base, cl.values("set"));
    SsrBench bench(size.width, size.height, frames, base);
    if (cl.has("images")) {
        const std::string images = outDir + "/images";
        createOutputFolder(images);
        bench.writeImagesTo(images);
    }
    std::vector<SsrBenchRow> rows;
    {
        ProgressBar progress(int(configs.size()), "bench ssr");
        for (const SsrBenchConfig& c : configs) {
            rows.push_back(bench.run(c));
            char label[160];
            std::snprintf(label, sizeof label, "%s: %.3f ms, %.1f dB", c.name.c_str(),
                          rows.back().medianMs, rows.back().psnrOnScreen);
            progress.step(label);
        }
    }
    markParetoFront(
        rows, [](const SsrBenchRow& r) { return r.medianMs; },
        [](const SsrBenchRow& r) { return r.psnrOnScreen; });
    BenchInfo info;
    info.device = bench.device();
    info.clock = bench.clock();
    info.width = size.width;
    info.height = size.height;
    info.frames = frames;
    info.timedFrames = bench.timedFrames();
    info.reflectivePixels = bench.reflectivePixelsPerFrame();
    info.onScreenPixels = bench.onScreenPixelsPerFrame();
    info.defaultName = defaultRowName(rows, base);
    const std::string markdown = ssrMarkdown(rows, info) + targets(rows, info);
    std::fputs(markdown.c_str(), stdout);
    writeBenchReport(outDir, "ssr", ssrCsv(rows), markdown, ssrGnuplot(rows, info, "ssr.png"));
    if (cl.has("json")) {
        nlohmann::json doc;
        doc["device"] = info.device;
        doc["clock"] = info.clock;
        doc["size"] = {size.width, size.height};
        for (const SsrBenchRow& r : rows) {
            nlohmann::json passes = nlohmann::json::object();
            for (const auto& [name, ms] : r.passMs) {
                passes[name] = ms;
            }
            doc["rows"].push_back({{"name", r.config.name},
                                   {"medianMs", r.medianMs},
                                   {"psnr", r.psnr},
                                   {"psnrOnScreen", r.psnrOnScreen},
                                   {"ssim", r.ssim},
                                   {"meanError", r.meanError},
                                   {"coverage", r.coverage},
                                   {"fetches", r.fetches},
                                   {"stillFlicker", r.stillFlicker},
                                   {"driveChange", r.driveChange},
                                   {"driveChangeP99", r.driveChangeP99},
                                   {"pareto", r.pareto},
                                   {"passMs", passes}});
        }
        writeTextFile(cl.value("json"), doc.dump(2) + "\n");
    }
    return kExitOk;
}

} // namespace cliphud
