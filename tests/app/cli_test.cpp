// The cliphud command line end to end: help, exit codes, error messages, headless rendering
// with no X server.

#include "app/io/png_file.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/image_compare.h"
#include "render/settings.h"
#include "tests/support/read_file.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace cliphud::test {
namespace {

const char* kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

TEST(Cli, HelpForEveryCommand) {
    for (const char* cmd : {"--help", "view --help", "render --help", "info --help", "help"}) {
        CommandResult r = runCliphud(cmd, kNoDisplay);
        EXPECT_EQ(r.exitCode, 0) << cmd << ": " << r.err;
        EXPECT_NE(r.out.find("usage: cliphud"), std::string::npos) << cmd;
    }
    EXPECT_NE(runCliphud("render --help").out.find("--out DIR"), std::string::npos);
    EXPECT_NE(runCliphud("view --help").out.find("F12"), std::string::npos);
}

TEST(Cli, UsageErrorsExitWith2) {
    struct Case {
        const char* args;
        const char* mentions;
    } cases[] = {
        {"frobnicate", "unknown command 'frobnicate'"},
        {"render", "--out DIR is required"},
        {"render --out x --size 12by7", "--size"},
        {"render --out x --size 0x10", "--size"},
        {"render --out x --frames -3", "--frames"},
        {"render --out x --bogus", "unknown option '--bogus'"},
        {"render --out", "needs a value"},
        {"info a.gltf b.gltf", "unexpected argument"},
        {"view --screenshot x.png", "--screenshot needs --frames"},
        {"render --out x --set ssr.maxSteps=lots", "ssr.maxSteps"},
        {"render --out x --set bogus.key=1", "unknown setting 'bogus.key'"},
        {"info --set render.msaa=3", "one of 1 2 4 8"},
    };
    for (const Case& c : cases) {
        CommandResult r = runCliphud(c.args, kNoDisplay);
        EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << c.args << ": " << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected: " << r.err;
    }
}

TEST(Cli, BadInputFilesExitWith3AndNameTheFile) {
    std::string dir = freshDir("bad_inputs");
    writeText(dir + "/broken.gltf", "{ this is not json");
    writeText(dir + "/notes.txt", "hello");
    nlohmann::json missing = triangleGltf();
    missing["buffers"][0]["uri"] = "absent.bin";
    writeText(dir + "/missing_buffer.gltf", missing.dump());
    struct Case {
        std::string file;
        std::string mentions;
    } cases[] = {
        {dir + "/nope.gltf", "No such file"},
        {dir + "/broken.gltf", "broken.gltf: "},
        {dir + "/notes.txt", "not a glTF scene"},
        {dir + "/missing_buffer.gltf", "absent.bin"},
    };
    for (const Case& c : cases) {
        for (const std::string& cmd :
             {std::string("info "), std::string("render --out ") + dir + "/o "}) {
            CommandResult r = runCliphud(cmd + c.file, kNoDisplay);
            EXPECT_EQ(r.exitCode, 3) << cmd << c.file << ": " << r.err;
            EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
            EXPECT_NE(r.err.find(c.mentions), std::string::npos) << r.err;
            EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected: " << r.err;
        }
    }
}

TEST(Cli, InfoDescribesAScene) {
    std::string dir = freshDir("info");
    writeText(dir + "/tri.gltf", triangleGltf().dump());
    CommandResult r = runCliphud("info " + dir + "/tri.gltf", kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("nodes: 2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 triangles drawn"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("red"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("main"), std::string::npos) << r.out;

    CommandResult builtIn = runCliphud("info", kNoDisplay);
    ASSERT_EQ(builtIn.exitCode, 0) << builtIn.err;
    EXPECT_NE(builtIn.out.find("wet road"), std::string::npos) << builtIn.out;
}

TEST(Cli, RenderWritesNumberedPngsWithoutADisplay) {
    std::string dir = freshDir("render_headless");
    CommandResult r = runCliphud("render --out " + dir + " --size 160x90 --frames 2", kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("wrote 2 frames"), std::string::npos) << r.out;
    for (const char* name : {"frame_00000.png", "frame_00001.png"}) {
        Image img = readPng(dir + "/" + name);
        EXPECT_EQ(img.width, 160);
        EXPECT_EQ(img.height, 90);
        ImageVariety v = measureVariety(img);
        EXPECT_GT(v.distinctColours, 100) << name;
        EXPECT_GT(v.lumaStdDev, 10.0) << name;
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/frame_00002.png"));
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().extension(), ".png") << "left behind: " << entry.path();
    }
}

TEST(Cli, RenderOfAGltfFileUsesItsCamera) {
    std::string dir = freshDir("render_gltf");
    writeText(dir + "/tri.gltf", triangleGltf().dump());
    CommandResult r =
        runCliphud("render " + dir + "/tri.gltf --out " + dir + " --size 64x64", kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Image img = readPng(dir + "/frame_00000.png");
    // The camera at z=5 looks down -Z; the red triangle spans (0.2..1.2, 0.2..1.2) at z=0,
    // so it appears up and to the right of the centre.
    int red = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            if (p[0] > 100 && p[1] < 60 && p[2] < 60) {
                ++red;
                EXPECT_GT(x, 32);
                EXPECT_LT(y, 32);
            }
        }
    }
    EXPECT_GT(red, 10);
}

TEST(Cli, InfoPrintsThePassesAndWhy) {
    CommandResult r = runCliphud("info", kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("yes ssr-composite"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("yes hiz-build"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wet asphalt"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no  msaa-resolve      render.msaa=1"), std::string::npos) << r.out;
    CommandResult off = runCliphud("info --set ssr.enabled=false --set render.msaa=4", kNoDisplay);
    ASSERT_EQ(off.exitCode, 0) << off.err;
    for (const char* pass : {"ssr-trace", "ssr-composite", "hiz-build"}) {
        EXPECT_NE(off.out.find("no  " + std::string(pass) +
                               std::string(18 - std::strlen(pass), ' ') + "ssr.enabled=false"),
                  std::string::npos)
            << off.out;
    }
    EXPECT_NE(off.out.find("yes msaa-resolve"), std::string::npos) << off.out;
    CommandResult list = runCliphud("info --settings", kNoDisplay);
    EXPECT_NE(list.out.find("ssr.maxSteps"), std::string::npos);
}

TEST(Cli, StatsFileListsPassesTimesAndTargets) {
    std::string dir = freshDir("stats");
    CommandResult r = runCliphud("render --out " + dir + " --size 64x36 --frames 2 --stats " + dir +
                                     "/stats.json --set render.msaa=4",
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir + "/stats.json");
    nlohmann::json doc = nlohmann::json::parse(in);
    ASSERT_EQ(doc["frames"].size(), 2u);
    const auto& f = doc["frames"][1];
    EXPECT_EQ(f["clock"], "glfinish-steady-clock");
    std::vector<std::string> ran;
    for (const auto& p : f["passes"]) {
        if (p["ran"].get<bool>()) {
            ran.push_back(p["name"]);
            EXPECT_GE(p["ms"].get<double>(), 0.0);
        }
    }
    // The road scene has tracked objects, so the HUD's depth test and overlay run too, and
    // glass car windows, so the scene colour is copied for them; the sun casts shadows. The
    // composite resolves the half-resolution hits itself.
    EXPECT_EQ(ran, (std::vector<std::string>{"shadow-cascades", "forward", "transmission-copy",
                                             "transmission", "msaa-resolve", "hiz-build",
                                             "ssr-trace", "ssr-composite", "tonemap", "present",
                                             "overlay-occlusion", "overlay"}));
    std::size_t bytes = 0;
    for (const auto& t : f["targets"]) {
        bytes += t["bytes"].get<std::size_t>();
    }
    EXPECT_GT(bytes, 0u);
    EXPECT_EQ(f["targetPoolBytes"].get<std::size_t>() > 0, true);
    EXPECT_FALSE(std::filesystem::exists(dir + "/stats.json.partial"));
}

// The stats file records the settings the run started with (every row, typed) and, per frame,
// the ones a camera-path event changed since the frame before.
TEST(Cli, StatsFileRecordsTheSettingsAndTheirChanges) {
    const std::string dir = freshDir("stats_settings");
    {
        std::ofstream path(dir + "/toggle.json");
        path << R"({"version": 1, "keys": [{"t": 0, "eye": [0.5, 2, -4], "target": [0, 0.3, 24]},
                                           {"t": 1, "eye": [0.5, 2, -2], "target": [0, 0.3, 24]}],
                    "events": [{"t": 0.5, "set": {"ssr.enabled": false, "ssr.maxSteps": 16}}]})";
    }
    CommandResult r = runCliphud("render --size 64x36 --fps 4 --set render.msaa=2 --path " +
                                     shellQuote(dir + "/toggle.json") + " --stats " +
                                     shellQuote(dir + "/stats.json"),
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir + "/stats.json");
    nlohmann::json doc = nlohmann::json::parse(in);
    const nlohmann::json& settings = doc["settings"];
    EXPECT_EQ(settings.size(), settingSpecs().size());
    EXPECT_EQ(settings["render.msaa"], 2);
    EXPECT_EQ(settings["ssr.enabled"], true);
    EXPECT_EQ(settings["ssr.method"], "hiz");
    EXPECT_EQ(settings["stats.timing"], true); // --stats times every pass
    EXPECT_DOUBLE_EQ(settings["ssr.roughnessCutoff"].get<double>(), double(0.3f));
    const nlohmann::json& frames = doc["frames"];
    ASSERT_EQ(frames.size(), 5u); // t = 0, 0.25, ..., 1
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const nlohmann::json& changed = frames[i]["settingsChanged"];
        if (i == 2) { // t = 0.5: the event
            EXPECT_EQ(changed, (nlohmann::json{{"ssr.enabled", false}, {"ssr.maxSteps", 16}}));
        } else {
            EXPECT_TRUE(changed.empty()) << "frame " << i << ": " << changed.dump();
        }
    }
}

// Without --out, a run for its stats alone: every frame drawn and timed, nothing read back or
// written (no PNG in the working folder); without --out, --stats and --markers it is a usage
// error, and --video needs the frames --out would hold.
TEST(Cli, RenderWithoutOutWritesStatsAndNoImages) {
    std::string dir = freshDir("stats_only");
    CommandResult r = runCliphud("render --size 64x36 --frames 3 --stats stats.json",
                                 "cd " + dir + " && " + kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("rendered 3 frames (64x36), no images written"), std::string::npos)
        << r.out;
    std::ifstream in(dir + "/stats.json");
    nlohmann::json doc = nlohmann::json::parse(in);
    ASSERT_EQ(doc["frames"].size(), 3u);
    EXPECT_EQ(doc["frames"][2]["passes"][0]["name"], "shadow-cascades"); // the sun's
    EXPECT_EQ(doc["frames"][2]["passes"][1]["name"], "forward");
    EXPECT_EQ(doc["frames"][2]["shadows"]["textures"], 1);
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        files += e.path().filename() != "stats.json";
    }
    EXPECT_EQ(files, 0) << "only stats.json belongs in " << dir;

    CommandResult none = runCliphud("render --frames 2", kNoDisplay);
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_NE(none.err.find("--out DIR is required (or --stats/--markers alone"), std::string::npos)
        << none.err;
    CommandResult video =
        runCliphud("render --stats " + dir + "/s.json --video " + dir + "/v.mp4", kNoDisplay);
    EXPECT_EQ(video.exitCode, 2);
    EXPECT_NE(video.err.find("--video needs --out DIR"), std::string::npos) << video.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/s.json"));
}

TEST(Cli, UnwritableOutputIsARuntimeFailure) {
    std::string dir = freshDir("unwritable");
    writeText(dir + "/file", "x");
    CommandResult r = runCliphud("render --out " + dir + "/file/sub", kNoDisplay);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find(dir + "/file/sub"), std::string::npos) << r.err;
}

TEST(Cli, ViewerWithoutADisplaySaysSo) {
    CommandResult r = runCliphud("view --frames 1", kNoDisplay);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cliphud render"), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test

namespace cliphud::test {
namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        out.push_back(line);
    }
    return out;
}

TEST(Cli, BenchSsrWritesCsvTablePlotScriptAndPlot) {
    std::string dir = freshDir("bench_ssr");
    CommandResult r = runCliphud("bench ssr --size 96x54 --frames 4 --only 'hiz 64 thick 0.6' "
                                 "--out " +
                                     dir,
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The default row and its variants that share the name, plus the goals summary.
    EXPECT_NE(r.out.find("**hiz 64 thick 0.6, half** (default)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("default PSNR, object on screen"), std::string::npos) << r.out;
    std::vector<std::string> csv = lines(readFile(dir + "/ssr.csv"));
    ASSERT_GE(csv.size(), 2u);
    EXPECT_EQ(csv[0].rfind("name,method,variant,steps,step_size,stride,thickness,ssr_ms,psnr_db,"
                           "psnr_on_screen_db,psnr_hits_db,ssim,",
                           0),
              0u);
    EXPECT_EQ(csv[1].rfind("\"hiz 64 thick 0.6\",hiz,,64,0.5,", 0), 0u) << csv[1];
    // Where the time goes: each SSR pass of the row with its own median, in the order they ran.
    EXPECT_NE(csv[1].find(",\"hiz-build="), std::string::npos) << csv[1];
    EXPECT_NE(csv[1].find(";ssr-trace="), std::string::npos) << csv[1];
    EXPECT_NE(csv[1].find(";ssr-composite="), std::string::npos) << csv[1];
    EXPECT_NE(r.out.find("| hiz 64 thick 0.6, half | "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ssr-trace "), std::string::npos) << r.out;
    // The default's composite resolves its hits: no pass of its own.
    EXPECT_NE(r.out.find("hiz-build "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find(", ssr-resolve "), std::string::npos) << r.out;
    EXPECT_NE(readFile(dir + "/ssr.gp").find("Pareto front"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir + "/ssr.md"));
    if (runShell("command -v gnuplot").exitCode == 0) {
        Image plot = readPng(dir + "/ssr.png");
        EXPECT_GT(plot.width, 600);
    } else {
        EXPECT_NE(r.err.find("gnuplot is not installed"), std::string::npos) << r.err;
    }
}

TEST(Cli, BenchSsrPlanarAgainstItselfIsExact) {
    std::string dir = freshDir("bench_planar");
    CommandResult r =
        runCliphud("bench ssr --size 96x54 --frames 4 --only planar --out " + dir, kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("| planar (reference) | "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" | 100.0 | 100.0 | 100.0 | 1.000 | 100% | 0.0 | 0.0000 | "),
              std::string::npos)
        << r.out;
}

TEST(Cli, BenchSsrOnlyIsRepeatableAndKeepsRowsMatchingAny) {
    std::string dir = freshDir("bench_only_two");
    CommandResult r = runCliphud("bench ssr --size 96x54 --frames 4 --only planar --only "
                                 "'hiz 64 thick 0.6, half' --out " +
                                     dir,
                                 kNoDisplay);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> csv = lines(readFile(dir + "/ssr.csv"));
    ASSERT_EQ(csv.size(), 3u) << readFile(dir + "/ssr.csv");
    EXPECT_EQ(csv[1].rfind("\"planar (reference)\",", 0), 0u) << csv[1];
    EXPECT_EQ(csv[2].rfind("\"hiz 64 thick 0.6, half\",", 0), 0u) << csv[2];
}

TEST(Cli, BenchSsrRejectsAnOnlyThatMatchesNothing) {
    CommandResult r =
        runCliphud("bench ssr --only no-such-row --out " + freshDir("bench_none"), kNoDisplay);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("matches no configuration"), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test
