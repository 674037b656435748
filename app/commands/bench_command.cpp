// `cliphud bench ssr`: what each reflection method's accuracy costs in time. Every
// configuration renders the built-in road scene and is compared with the exact planar
// reference on the pixels where a reflection belongs; its time is the median over frames of its
// SSR passes, on the clock the driver makes meaningful (GPU timer queries, or glFinish + CPU
// clock on llvmpipe).

#include "app/cli/command_line.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "app/platform/egl_context.h"
#include "render/gl/readback.h"
#include "render/renderer.h"
#include "render/scene/default_scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace cliphud {
namespace {

struct BenchConfig {
    std::string name;
    std::vector<std::string> settings; // key=value
    bool moving = false;               // camera moves between frames (for source=previous)
};

struct BenchRow {
    std::string name;
    double medianMs = 0.0;
    double meanError = 0.0;   // mean |result - reference| in 8-bit units over reflection pixels
    double badFraction = 0.0; // share of those pixels off by more than 8
};

Camera benchCamera(const Scene& scene, int frame, bool moving) {
    Camera c = defaultCamera(scene);
    if (moving) {
        // 12 m/s forward at 30 fps and a slow pan: what a driving camera does.
        glm::vec3 forward = glm::normalize(c.target - c.eye);
        float yaw = glm::radians(0.5f) * float(frame);
        glm::vec3 turned{forward.x * std::cos(yaw) - forward.z * std::sin(yaw), forward.y,
                         forward.x * std::sin(yaw) + forward.z * std::cos(yaw)};
        c.eye += glm::vec3(0.0f, 0.0f, -0.4f) * float(frame);
        c.target = c.eye + turned * 10.0f;
    }
    return c;
}

double median(std::vector<double> v) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

class Bench {
public:
    Bench(int width, int height)
        : mContext(width, height), mScene(makeDefaultScene()), mGpu(mScene) {}

    Image render(Renderer& renderer, const Settings& settings, const Camera& camera, int frame) {
        FrameInput in;
        in.scene = &mScene;
        in.gpu = &mGpu;
        in.camera = camera;
        in.target = mContext.target();
        in.settings = &settings;
        in.sceneSeconds = 0.0;
        renderer.render(in);
        (void)frame;
        RenderTarget t = mContext.target();
        return gl::readPixels(t.framebuffer, t.width, t.height);
    }

    BenchRow run(const BenchConfig& config, int frames) {
        Renderer renderer;
        Renderer reference;
        Renderer off;
        Settings s;
        s.set("stats.timing", "true");
        for (const std::string& kv : config.settings) {
            s.assign(kv);
        }
        Settings refSettings;
        refSettings.set("ssr.method", "planar");
        Settings offSettings;
        offSettings.set("ssr.enabled", "false");
        std::vector<double> times;
        double errorSum = 0.0;
        std::size_t pixels = 0;
        std::size_t bad = 0;
        const int warmup = std::min(3, frames - 1);
        for (int f = 0; f < frames; ++f) {
            Camera cam = benchCamera(mScene, f, config.moving);
            Image img = render(renderer, s, cam, f);
            double ms = 0.0;
            for (const PassRecord& p : renderer.stats().passes) {
                bool ssrPass = p.name.rfind("ssr-", 0) == 0 || p.name == "hiz-build" ||
                               p.name == "forward-planar";
                if (!p.culled && ssrPass && p.milliseconds > 0.0) {
                    ms += p.milliseconds;
                }
            }
            mClock = renderer.stats().clock;
            if (f < warmup) {
                continue; // shader compilation and the first history frame
            }
            times.push_back(ms);
            Image ref = render(reference, refSettings, cam, f);
            Image base = render(off, offSettings, cam, f);
            for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
                int refGain = 0;
                int gain = 0;
                int err = 0;
                for (int c = 0; c < 3; ++c) {
                    refGain =
                        std::max(refGain, std::abs(int(ref.pixels[i + c]) - base.pixels[i + c]));
                    gain = std::max(gain, std::abs(int(img.pixels[i + c]) - base.pixels[i + c]));
                    err += std::abs(int(img.pixels[i + c]) - ref.pixels[i + c]);
                }
                if (refGain > 1 || gain > 1) {
                    ++pixels;
                    errorSum += err / 3.0;
                    bad += err / 3.0 > 8.0 ? 1 : 0;
                }
            }
        }
        BenchRow row;
        row.name = config.name;
        row.medianMs = median(times);
        row.meanError = pixels ? errorSum / double(pixels) : 0.0;
        row.badFraction = pixels ? double(bad) / double(pixels) : 0.0;
        return row;
    }

    const std::string& clock() const { return mClock; }
    std::string device() const { return mContext.description(); }

private:
    EglContext mContext;
    Scene mScene;
    GpuScene mGpu;
    std::string mClock;
};

std::vector<BenchConfig> ssrConfigs() {
    return {
        {"planar (reference)", {"ssr.method=planar"}},
        {"linear 32 steps (seed)", {"ssr.method=linear", "ssr.maxSteps=32"}},
        {"linear 64 steps (seed)", {"ssr.method=linear", "ssr.maxSteps=64"}},
        {"linear 128 steps (seed)", {"ssr.method=linear", "ssr.maxSteps=128"}},
        {"refine 64 steps", {"ssr.method=refine", "ssr.maxSteps=64"}},
        {"dda 64 steps stride 2", {"ssr.method=dda", "ssr.maxSteps=64", "ssr.stride=2"}},
        {"dda 128 steps stride 2", {"ssr.method=dda", "ssr.maxSteps=128", "ssr.stride=2"}},
        {"dda 128 steps stride 4", {"ssr.method=dda", "ssr.maxSteps=128", "ssr.stride=4"}},
        {"dda 256 steps stride 1", {"ssr.method=dda", "ssr.maxSteps=256", "ssr.stride=1"}},
        {"dda 128 stride 2, half res",
         {"ssr.method=dda", "ssr.maxSteps=128", "ssr.resolution=half"}},
        {"dda 128 stride 2, fragment",
         {"ssr.method=dda", "ssr.maxSteps=128", "ssr.stage=fragment"}},
        {"hiz 64 steps", {"ssr.method=hiz", "ssr.maxSteps=64"}},
        {"hiz 128 steps", {"ssr.method=hiz", "ssr.maxSteps=128"}},
        {"hiz 128 steps, fragment", {"ssr.method=hiz", "ssr.maxSteps=128", "ssr.stage=fragment"}},
        {"dda 128, moving, current", {"ssr.method=dda", "ssr.maxSteps=128"}, true},
        {"dda 128, moving, previous",
         {"ssr.method=dda", "ssr.maxSteps=128", "ssr.source=previous", "ssr.reprojection=false"},
         true},
        {"dda 128, moving, previous + reprojection",
         {"ssr.method=dda", "ssr.maxSteps=128", "ssr.source=previous", "ssr.reprojection=true"},
         true},
    };
}

} // namespace

int runBench(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud bench", "[ssr]",
        "Measures what accuracy costs in time, headless. 'ssr': every reflection method\n"
        "and setting against the exact planar reference on the built-in road scene.",
        {{"size", "WxH", "image size (default 1920x1080)"},
         {"frames", "N", "frames per configuration, 3 of them warm-up (default 20)"},
         {"only", "TEXT", "run only configurations whose name contains TEXT"},
         {"json", "FILE", "also write the results as JSON"}},
        1);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    if (!cl.positionals().empty() && cl.positionals()[0] != "ssr") {
        throw UsageError("cliphud bench: unknown benchmark '" + cl.positionals()[0] +
                         "' (known: ssr; the projection benchmarks are tests/bench)");
    }
    Size size = parseSize("size", cl.valueOr("size", "1920x1080"));
    int frames = parseInt("frames", cl.valueOr("frames", "20"), 4, 100000);
    std::string only = cl.valueOr("only", "");
    Bench bench(size.width, size.height);
    std::vector<BenchRow> rows;
    for (const BenchConfig& c : ssrConfigs()) {
        if (!only.empty() && c.name.find(only) == std::string::npos) {
            continue;
        }
        rows.push_back(bench.run(c, frames));
        std::fprintf(stderr, "bench: %-42s %8.3f ms\n", c.name.c_str(), rows.back().medianMs);
    }
    std::printf("SSR on the built-in road scene, %dx%d, %d frames per row (median of %d timed)\n",
                size.width, size.height, frames, frames - std::min(3, frames - 1));
    std::printf("device: %s\nclock: %s\n\n", bench.device().c_str(), bench.clock().c_str());
    std::printf(
        "| configuration | SSR ms (median) | mean error vs planar (8-bit) | pixels off by > 8 |\n");
    std::printf("|---|---|---|---|\n");
    for (const BenchRow& r : rows) {
        std::printf("| %s | %.3f | %.2f | %.1f%% |\n", r.name.c_str(), r.medianMs, r.meanError,
                    r.badFraction * 100.0);
    }
    if (cl.has("json")) {
        nlohmann::json doc;
        doc["device"] = bench.device();
        doc["clock"] = bench.clock();
        doc["size"] = {size.width, size.height};
        for (const BenchRow& r : rows) {
            doc["rows"].push_back({{"name", r.name},
                                   {"medianMs", r.medianMs},
                                   {"meanError", r.meanError},
                                   {"badFraction", r.badFraction}});
        }
        std::ofstream(cl.value("json")) << doc.dump(2) << "\n";
    }
    return kExitOk;
}

} // namespace cliphud
