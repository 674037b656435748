// `cliphud bench frame`: the whole frame, every pass, on the road scenes along their drives, at
// the sizes, object counts and MSAA levels asked for (app/bench/frame_bench.* measures,
// frame_report.* writes); this file is its command line.

#include "app/bench/frame_bench.h"
#include "app/bench/frame_report.h"
#include "app/bench/report_files.h"
#include "app/cli/command_line.h"
#include "app/cli/progress_bar.h"
#include "app/cli/setting_overrides.h"
#include "app/commands/bench_selection.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"

#include <cstdio>
#include <sstream>

namespace cliphud {
namespace {

std::vector<std::string> listOf(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
        items.push_back(item);
    }
    return items;
}

} // namespace

int runBenchFrame(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud bench frame", "",
        "Measures the whole frame, every pass, headless, on the wet road by day (the built-in\n"
        "drive) and at night (its own camera), over a grid of image sizes, tracked-object\n"
        "counts (a generated tracks file, beside the scene's own objects) and MSAA levels:\n"
        "GPU timer queries on a GPU, glFinish and the CPU clock on llvmpipe, and the main\n"
        "thread's CPU time per frame beside it.",
        {{"sizes", "WxH,...", "image sizes (default 1920x1080,3840x2160)"},
         {"objects", "N,...", "tracked-object counts (default 0,1000,10000)"},
         {"msaa", "N,...", "MSAA levels, 1 = off (default 1,4)"},
         {"scenes", "NAME,...", "day, night or both (default day,night; none with --scene alone)"},
         {"scene", "FILE",
          "also measure this scene file, along its animated camera if it has one "
          "(repeatable)"},
         {"frames", "N", "frames per configuration, 2 of them warm-up (default 10)"},
         {"only", "TEXT", "only configurations whose name holds TEXT (repeatable)"},
         {"set", "KEY=VALUE", "a setting every configuration starts from (repeatable)"},
         {"out", "DIR",
          "where frame.csv, frame.md, frame.gp, frame.png and the tracks files go (default "
          "out/bench-frame)"}},
        0);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    std::vector<std::pair<int, int>> sizes;
    for (const std::string& s : listOf(cl.valueOr("sizes", "1920x1080,3840x2160"))) {
        const Size size = parseSize("sizes", s);
        sizes.emplace_back(size.width, size.height);
    }
    std::vector<int> objects, msaa;
    for (const std::string& n : listOf(cl.valueOr("objects", "0,1000,10000"))) {
        objects.push_back(parseInt("objects", n, 0, 100000));
    }
    for (const std::string& n : listOf(cl.valueOr("msaa", "1,4"))) {
        const int m = parseInt("msaa", n, 1, 8);
        if (m != 1 && m != 2 && m != 4 && m != 8) {
            throw UsageError("--msaa: expected 1, 2, 4 or 8 samples, got '" + n + "'");
        }
        msaa.push_back(m);
    }
    std::vector<std::string> scenes = cl.has("scene") && !cl.has("scenes")
                                          ? std::vector<std::string>{}
                                          : listOf(cl.valueOr("scenes", "day,night"));
    for (const std::string& s : scenes) {
        if (s != "day" && s != "night") {
            throw UsageError("--scenes: expected day and/or night, got '" + s + "'");
        }
    }
    for (const std::string& file : cl.values("scene")) {
        scenes.push_back(file);
    }
    if (sizes.empty() || objects.empty() || msaa.empty() || scenes.empty()) {
        throw UsageError("cliphud bench frame: --sizes, --objects, --msaa and --scenes each "
                         "need at least one value");
    }
    const int frames = parseInt("frames", cl.valueOr("frames", "10"), 3, 100000);
    const std::vector<FrameBenchConfig> configs = selectConfigurations(
        frameBenchGrid(scenes, sizes, objects, msaa), cl.values("only"), "cliphud bench frame",
        [](const FrameBenchConfig& c) { return c.name(); });
    const std::string outDir = cl.valueOr("out", "out/bench-frame");
    createOutputFolder(outDir);
    Settings base;
    applySettingOverrides(base, cl.values("set"));
    FrameBench bench(frames, base, outDir);
    std::vector<FrameBenchRow> rows;
    {
        ProgressBar progress(int(configs.size()), "bench frame");
        for (const FrameBenchConfig& c : configs) {
            rows.push_back(bench.run(c));
            char label[200];
            std::snprintf(label, sizeof label, "%s: %.2f ms, CPU %.2f ms", c.name().c_str(),
                          rows.back().frameMs, rows.back().cpuMs);
            progress.step(label);
        }
    }
    FrameBenchInfo info;
    info.device = bench.device();
    info.clock = bench.clock();
    info.frames = frames;
    info.timedFrames = bench.timedFrames();
    const std::string markdown = frameMarkdown(rows, info) + frameGoals(rows, info);
    std::fputs(markdown.c_str(), stdout);
    writeBenchReport(outDir, "frame", frameCsv(rows), markdown,
                     frameGnuplot(rows, info, "frame.png"));
    return kExitOk;
}

} // namespace cliphud
