// `cliphud bench lights`: a frame's cost against the number of lamps on a street at night,
// clustered light culling against the plain loop over every light (app/bench/light_bench.*
// measures, light_report.* writes); this file is its command line.

#include "app/bench/light_bench.h"
#include "app/bench/light_report.h"
#include "app/bench/report_files.h"
#include "app/cli/command_line.h"
#include "app/cli/progress_bar.h"
#include "app/commands/bench_selection.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "render/settings.h"

#include <cstdio>
#include <sstream>

namespace cliphud {

int runBenchLights(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud bench lights", "",
        "Measures the frame against the number of lamps along a road at night made in code\n"
        "(spot and point lights on poles along both sides, and the sun), headless: clustered\n"
        "light culling (the light-cull pass) against every pixel looping over every light,\n"
        "whose image is the reference.",
        {{"size", "WxH", "image size (default 1920x1080)"},
         {"frames", "N", "frames per row, 3 of them warm-up (default 20)"},
         {"lamps", "N,N,...", "lamp counts (default 16,256,1024,4096)"},
         {"images", "", "also write each lamp count's last clustered frame to DIR/lights_N.png"},
         {"out", "DIR",
          "where lights.csv, lights.md, lights.gp and lights.png go (default "
          "out/bench-lights)"}},
        0);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    const Size size = parseSize("size", cl.valueOr("size", "1920x1080"));
    const int frames = parseInt("frames", cl.valueOr("frames", "20"), 4, 100000);
    std::vector<int> counts;
    {
        std::stringstream list(cl.valueOr("lamps", "16,256,1024,4096"));
        std::string item;
        while (std::getline(list, item, ',')) {
            counts.push_back(parseInt("lamps", item, 0, 65536));
        }
    }
    const std::string outDir = cl.valueOr("out", "out/bench-lights");
    createOutputFolder(outDir);
    LightBench bench(size.width, size.height, frames);
    if (cl.has("images")) {
        bench.writeImagesTo(outDir);
    }
    std::vector<LightBenchRow> rows;
    {
        ProgressBar progress(int(counts.size()), "bench lights");
        for (int lamps : counts) {
            for (const LightBenchRow& r : bench.run(lamps)) {
                rows.push_back(r);
            }
            char label[160];
            std::snprintf(label, sizeof label, "%d lamps: %.1f ms clustered, %.1f ms plain", lamps,
                          rows[rows.size() - 2].frameMs, rows.back().frameMs);
            progress.step(label);
        }
    }
    LightBenchInfo info;
    info.device = bench.device();
    info.clock = bench.clock();
    info.width = bench.width();
    info.height = bench.height();
    info.timedFrames = bench.timedFrames();
    info.threshold = Settings().options().lights.clusterThreshold;
    const std::string markdown = lightsMarkdown(rows, info);
    std::fputs(markdown.c_str(), stdout);
    writeBenchReport(outDir, "lights", lightsCsv(rows), markdown,
                     lightsGnuplot(rows, info, "lights.png"));
    return kExitOk;
}

} // namespace cliphud
