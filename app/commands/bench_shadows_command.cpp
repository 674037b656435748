// `cliphud bench shadows`: what the sun's shadow maps' accuracy costs in time and memory
// (app/bench/shadow_bench.* measures, shadow_report.* writes); this file is its command line.

#include "app/bench/pareto.h"
#include "app/bench/report_files.h"
#include "app/bench/shadow_bench.h"
#include "app/bench/shadow_report.h"
#include "app/cli/command_line.h"
#include "app/cli/progress_bar.h"
#include "app/cli/setting_overrides.h"
#include "app/commands/bench_selection.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "render/settings.h"

#include <cstdio>

namespace cliphud {

int runBenchShadows(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud bench shadows", "",
        "Measures the sun's cascaded shadow maps, headless: map size, cascade count and filter\n"
        "size against exact hard shadows ray-cast on the CPU, on the dry road along the bench\n"
        "path.",
        {{"size", "WxH", "image size (default 960x540: the reference is cast on the CPU)"},
         {"frames", "N", "frames per configuration, 2 of them warm-up (default 8)"},
         {"only", "TEXT", "run only configurations whose name contains TEXT (repeatable: any)"},
         {"set", "KEY=VALUE", "start every row from this setting (repeatable)"},
         {"out", "DIR",
          "where shadows.csv, shadows.md, shadows.gp and shadows.png go (default "
          "out/bench-shadows)"}},
        0);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    const Size size = parseSize("size", cl.valueOr("size", "960x540"));
    const int frames = parseInt("frames", cl.valueOr("frames", "8"), 3, 100000);
    const std::vector<std::string> only = cl.values("only");
    const std::string outDir = cl.valueOr("out", "out/bench-shadows");
    const std::vector<ShadowBenchConfig> configs =
        selectConfigurations(shadowBenchGrid(), only, "cliphud bench shadows",
                             [](const ShadowBenchConfig& c) { return c.name(); });
    createOutputFolder(outDir);
    Settings base;
    applySettingOverrides(base, cl.values("set"));
    ShadowBench bench(size.width, size.height, frames, base);
    std::vector<ShadowBenchRow> rows;
    {
        ProgressBar progress(int(configs.size()), "bench shadows");
        for (const ShadowBenchConfig& c : configs) {
            rows.push_back(bench.run(c));
            char label[160];
            std::snprintf(label, sizeof label, "%s: %.2f + %.2f ms, error %.2f", c.name().c_str(),
                          rows.back().medianMs, rows.back().forwardMs,
                          100.0 * rows.back().meanError);
            progress.step(label);
        }
    }
    // The lookups and the filter are paid in the forward pass: both times are the cost.
    markParetoFront(
        rows, [](const ShadowBenchRow& r) { return r.medianMs + r.forwardMs; },
        [](const ShadowBenchRow& r) { return -r.meanError; });
    ShadowBenchInfo info;
    info.device = bench.device();
    info.clock = bench.clock();
    info.width = size.width;
    info.height = size.height;
    info.frames = frames;
    info.comparedPixels = bench.comparedPixels();
    info.referenceSeconds = bench.referenceSeconds();
    const Settings defaultSettings;
    const ShadowOptions& defaults = defaultSettings.options().shadows;
    info.defaults = {defaults.mapSize, defaults.cascades, int(defaults.filter)};
    const std::string markdown = shadowMarkdown(rows, info);
    std::fputs(markdown.c_str(), stdout);
    writeBenchReport(outDir, "shadows", shadowCsv(rows), markdown,
                     shadowGnuplot(rows, info, "shadows.png"));
    return kExitOk;
}

} // namespace cliphud
