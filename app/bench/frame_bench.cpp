#include "app/bench/frame_bench.h"

#include "app/bench/gpu_warm_up.h"
#include "app/bench/median.h"
#include "app/bench/pass_samples.h"
#include "app/frame/frame_session.h"
#include "app/io/path_file.h"
#include "app/io/scene_file.h"
#include "app/platform/egl_context.h"
#include "app/tracking/tracking_sources.h"
#include "render/graph/pass_timer.h"
#include "render/path/path_playback.h"
#include "render/scene/road_scenes.h"
#include "render/view_framing.h"

#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

namespace cliphud {
namespace {

constexpr double kFps = 30.0;

double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

} // namespace

std::string FrameBenchConfig::name() const {
    const bool builtIn = scene == "day" || scene == "night";
    return (builtIn ? scene : std::filesystem::path(scene).stem().string()) + " " +
           std::to_string(width) + "x" + std::to_string(height) + ", " + std::to_string(objects) +
           " objects, msaa " + std::to_string(msaa);
}

double FrameBenchRow::passesMatching(bool (*which)(const std::string& pass)) const {
    double sum = 0.0;
    for (const auto& [name, ms] : passMs) {
        sum += which(name) ? ms : 0.0;
    }
    return sum;
}

bool ssrPass(const std::string& pass) {
    return pass.rfind("ssr-", 0) == 0 || pass == "hiz-build";
}

bool hudPass(const std::string& pass) {
    return pass == "overlay-occlusion" || pass == "overlay";
}

std::vector<FrameBenchConfig> frameBenchGrid(const std::vector<std::string>& scenes,
                                             const std::vector<std::pair<int, int>>& sizes,
                                             const std::vector<int>& objects,
                                             const std::vector<int>& msaa) {
    std::vector<FrameBenchConfig> grid;
    for (const std::string& scene : scenes) {
        for (const auto& [w, h] : sizes) {
            for (int n : objects) {
                for (int m : msaa) {
                    grid.push_back({scene, w, h, n, m});
                }
            }
        }
    }
    return grid;
}

std::string benchTracksJson(int count) {
    // Rows of four lanes along the first 600 m of road ahead of the drive (z from 20 to -580),
    // with a spread across the verges; the pattern repeats with a small offset so no two
    // objects coincide.
    nlohmann::json objects = nlohmann::json::array();
    for (int i = 0; i < count; ++i) {
        const int lane = i % 4;
        const int row = (i / 4) % 300;
        const int layer = i / 1200;
        const double x = -5.4 + 3.6 * lane + 0.37 * layer;
        const double z = 20.0 - 2.0 * row - 0.53 * layer;
        nlohmann::json o{{"id", "bench " + std::to_string(i)},
                         {"position", {x, 0.8, z}},
                         {"label", "Car " + std::to_string(i)}};
        if (i % 10 == 9) {
            o["kind"] = "waypoint";
        } else {
            o["halfExtent"] = {0.9, 0.75, 2.2};
        }
        objects.push_back(o);
    }
    return nlohmann::json{{"objects", objects}}.dump() + "\n";
}

struct FrameBench::State {
    State(int f, const Settings& b, std::string dir)
        : context(64, 64), frames(f), base(b), tracksDir(std::move(dir)) {}

    int warmup() const { return std::min(2, frames - 1); }

    std::string tracksFile(int count) {
        const std::string path = tracksDir + "/tracks_" + std::to_string(count) + ".json";
        if (written.insert(count).second) {
            std::ofstream out(path, std::ios::binary | std::ios::trunc);
            out << benchTracksJson(count);
            if (!out) {
                throw std::runtime_error(path + ": cannot write the bench's tracks file");
            }
        }
        return path;
    }

    EglContext context;
    int frames;
    Settings base;
    std::string tracksDir;
    std::set<int> written;
};

FrameBench::FrameBench(int frames, const Settings& base, std::string tracksDir)
    : mState(std::make_unique<State>(std::max(frames, 2), base, std::move(tracksDir))) {}

FrameBench::~FrameBench() = default;

std::string FrameBench::device() const {
    return mState->context.description();
}

int FrameBench::timedFrames() const {
    return mState->frames - mState->warmup();
}

FrameBenchRow FrameBench::run(const FrameBenchConfig& config) {
    State& st = *mState;
    st.context.resize(config.width, config.height);
    Settings settings = st.base;
    settings.change([&](Options& o) {
        o.stats.timing = true;
        o.render.msaa = config.msaa;
    });
    const bool day = config.scene == "day";
    const bool file = !day && config.scene != "night";
    Scene scene = day ? wetRoadScene() : file ? loadScene(config.scene) : nightRoadScene();
    // The drive: by day the built-in one; at night, and in a file with an animated camera, the
    // scene's own camera; a file without one is seen from its framed view, held still.
    const bool animatedCamera = !day && pathSceneCamera("scene", scene) >= 0;
    PathPlayback path(resolvePath(animatedCamera ? "scene" : "default", scene));
    path.setPlaying(false);
    const int lensIndex = animatedCamera ? pathSceneCamera("scene", scene) : -1;
    const Camera lens = lensIndex >= 0
                            ? cameraFromScene(scene, lensIndex)
                            : defaultCamera(scene, float(config.width) / float(config.height));
    std::unique_ptr<TrackingSources> tracking;
    if (config.objects > 0) {
        tracking = std::make_unique<TrackingSources>(scene, st.tracksFile(config.objects),
                                                     std::nullopt, FeedClock::Scene);
    }
    FrameSession session(std::move(scene), HudHook::Mode::Headless, std::move(tracking));
    const bool stillFrame = file && !animatedCamera;
    const Camera framed =
        framedView(session.scene().bounds(), float(config.width) / float(config.height),
                   settings.options().view);
    auto draw = [&](int f) {
        const double seconds = double(f) / kFps;
        session.advance(seconds, settings.options().scene.animation, settings.options().tracking);
        path.seek(path.evaluator().start() + seconds * path.speed());
        session.draw({stillFrame ? framed : path.pose().camera(lens), st.context.target(),
                      &settings.options()});
    };
    if (chooseTimerClock() == TimerClock::GpuTimerQuery) {
        warmUpGpu(st.frames, st.warmup(), draw);
    } else {
        for (int f = 0; f < st.warmup(); ++f) {
            draw(f);
        }
    }
    std::vector<double> frame, cpu;
    PassSamples passTimes;
    for (int f = st.warmup(); f < st.frames; ++f) {
        const double before = threadCpuMs();
        draw(f);
        cpu.push_back(threadCpuMs() - before);
        mClock = session.stats().clock;
        double sum = 0.0;
        for (const PassRecord& p : session.stats().passes) {
            if (p.culled || p.milliseconds < 0.0) {
                continue;
            }
            sum += p.milliseconds;
            passTimes.add(p.name, p.milliseconds);
        }
        frame.push_back(sum);
    }
    FrameBenchRow row;
    row.config = config;
    row.frameMs = median(frame);
    row.cpuMs = median(cpu);
    row.tracked = session.tracked().size();
    row.targetBytes = session.stats().poolBytes;
    row.triangles = session.stats().trianglesDrawn;
    row.passMs = passTimes.medians();
    return row;
}

} // namespace cliphud
