// `cliphud bench ibl`: what the image-based lighting prefilter's accuracy costs in time and
// memory (app/bench/ibl_bench.* measures, ibl_report.* writes); this file is its command line.

#include "app/bench/bench_report.h"
#include "app/bench/report_files.h"
#include "app/bench/ibl_bench.h"
#include "app/bench/ibl_report.h"
#include "app/bench/pareto.h"
#include "app/cli/command_line.h"
#include "app/cli/progress_bar.h"
#include "app/commands/bench_selection.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "render/settings.h"

#include <cstdio>
#include <filesystem>

namespace cliphud {

int runBenchIbl(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud bench ibl", "",
        "Measures the image-based lighting prefilter, headless: specular samples, face size,\n"
        "mip count and SH9 or map irradiance against a brute-force Monte Carlo reference of a\n"
        "generated high-dynamic-range environment ('sun') and the built-in sky ('sky').",
        {{"runs", "N", "timed prefilters per configuration, after one warm-up (default 5)"},
         {"directions", "N", "error measured at 6 x N^2 directions (default 16)"},
         {"reference-samples", "N", "Monte Carlo samples per reference direction (default 65536)"},
         {"only", "TEXT", "run only configurations whose name contains TEXT (repeatable: any)"},
         {"quick", "", "a small sweep for tests: 2 runs, 6^2 directions, 4096 reference samples"},
         {"out", "DIR", "where ibl.csv, ibl.md, ibl.gp and ibl.png go (default out/bench-ibl)"}},
        0);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    const bool quick = cl.has("quick");
    IblBenchSetup setup;
    setup.runs = parseInt("runs", cl.valueOr("runs", quick ? "2" : "5"), 1, 1000);
    setup.evalSize = parseInt("directions", cl.valueOr("directions", quick ? "6" : "16"), 1, 256);
    setup.referenceSamples = parseInt(
        "reference-samples", cl.valueOr("reference-samples", quick ? "4096" : "65536"), 2, 1 << 22);
    const std::vector<std::string> only = cl.values("only");
    const std::string outDir = cl.valueOr("out", "out/bench-ibl");
    const std::vector<IblBenchConfig> configs =
        selectConfigurations(iblBenchGrid(), only, "cliphud bench ibl",
                             [](const IblBenchConfig& c) { return c.name(); });
    createOutputFolder(outDir);
    IblBench bench(setup);
    std::vector<IblBenchRow> rows;
    {
        ProgressBar progress(int(configs.size()), "bench ibl");
        for (const IblBenchConfig& c : configs) {
            rows.push_back(bench.run(c));
            char label[160];
            std::snprintf(label, sizeof label, "%s: %.1f ms, specular %.2f", c.name().c_str(),
                          rows.back().medianMs, 100.0 * rows.back().specularLogRmseAll);
            progress.step(label);
        }
    }
    IblBenchInfo info;
    info.device = bench.device();
    info.clock = bench.clock();
    info.setup = setup;
    info.defaults = prefilterKnobs(Settings().options().env);
    for (int level = 0; level < setup.roughnessLevels; ++level) {
        info.roughness.push_back(bench.roughness(level));
    }
    for (const IblBenchRow& r : rows) {
        bool seen = false;
        for (const std::string& e : info.environments) {
            seen = seen || e == r.config.environment;
        }
        if (!seen) {
            info.environments.push_back(r.config.environment);
            info.referenceNoise.push_back(bench.referenceNoise(r.config.environment));
            info.referenceMs.push_back(bench.referenceMs(r.config.environment));
        }
    }
    // Each environment's front: time against specular error (less error is better).
    for (const std::string& env : info.environments) {
        std::vector<double> cost, quality;
        std::vector<std::size_t> index;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (rows[i].config.environment == env) {
                cost.push_back(rows[i].medianMs);
                quality.push_back(-rows[i].specularLogRmseAll);
                index.push_back(i);
            }
        }
        const std::vector<bool> front = paretoFront(cost, quality);
        for (std::size_t j = 0; j < index.size(); ++j) {
            rows[index[j]].pareto = front[j];
        }
    }
    const std::string markdown = iblMarkdown(rows, info);
    std::fputs(markdown.c_str(), stdout);
    writeBenchReport(outDir, "ibl", iblCsv(rows, info), markdown,
                     iblGnuplot(rows, info, "ibl.png"));
    return kExitOk;
}

} // namespace cliphud
