#include "app/bench/shadow_bench.h"

#include "app/bench/gpu_warm_up.h"
#include "app/bench/median.h"
#include "app/bench/ssr_bench.h"
#include "app/frame/frame_session.h"
#include "app/platform/egl_context.h"
#include "render/graph/pass_timer.h"
#include "render/passes/forward_pass.h"
#include "render/raycast/shadow_reference.h"
#include "render/scene/road_scenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace cliphud {
namespace {

using Readback = std::map<std::string, std::vector<float>>;

bool isShadowPass(const std::string& name) {
    return name.rfind("shadow", 0) == 0;
}

double luminance(const float* rgba) {
    return 0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2];
}

} // namespace

std::string ShadowBenchConfig::name() const {
    return std::to_string(mapSize) + " px, " + std::to_string(cascades) +
           (cascades == 1 ? " cascade" : " cascades") + ", filter " + std::to_string(filter);
}

std::vector<std::string> ShadowBenchConfig::settings() const {
    return {"shadows.mapSize=" + std::to_string(mapSize),
            "shadows.cascades=" + std::to_string(cascades),
            "shadows.filter=" + std::to_string(filter)};
}

std::vector<ShadowBenchConfig> shadowBenchGrid() {
    std::vector<ShadowBenchConfig> grid;
    for (int size : {512, 1024, 2048, 4096}) {
        for (int cascades : {1, 2, 3, 4}) {
            for (int filter : {1, 3, 5}) {
                grid.push_back({size, cascades, filter});
            }
        }
    }
    return grid;
}

struct ShadowBench::State {
    State(int w, int h, int f, const Settings& b)
        : context(w, h), scene(dryRoadScene()), width(w), height(h), frames(f), base(b) {
        // The sun alone: no environment light, no reflections, no HUD, one sample
        // per pixel.
        for (const char* kv :
             {"env.source=none", "ssr.enabled=false", "overlay.enabled=false", "render.msaa=1"}) {
            base.assign(kv);
        }
        unshadowed = base;
        unshadowed.assign("shadows.lights=none");
    }

    FrameSession session() const { return FrameSession(scene, HudHook::Mode::Headless); }

    void draw(FrameSession& s, const Settings& settings, int frame, Readback* readback) {
        s.draw({ssrBenchCamera(scene, frame), context.target(), &settings.options(), {}, readback});
    }

    int warmup() const { return std::min(2, frames - 1); }

    struct FrameReference {
        ReferenceShadows exact;
        std::vector<float> unshadowed; // HDR colour without shadows, GL order
    };

    const FrameReference& reference(int f) {
        auto found = references.find(f);
        if (found != references.end()) {
            return found->second;
        }
        FrameReference ref;
        FrameSession s = session();
        Readback rb{{"hdr colour", {}}};
        draw(s, unshadowed, f, &rb);
        ref.unshadowed = std::move(rb["hdr colour"]);
        if (!bvh) {
            bvh = std::make_unique<TriangleBvh>(TriangleBvh::fromScene(scene));
        }
        const SkyParameters sky = skyParameters(scene);
        ReferenceLight sun;
        sun.directional = true;
        sun.direction = sky.sunDirection;
        sun.angularRadius = 0.00466f; // the sun's: its penumbra is real, so soft edges can be right
        const auto start = std::chrono::steady_clock::now();
        ref.exact = referenceShadows(*bvh, ssrBenchCamera(scene, f), width, height, sun);
        referenceSeconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return references.emplace(f, std::move(ref)).first->second;
    }

    EglContext context;
    Scene scene;
    int width, height, frames;
    Settings base;
    Settings unshadowed;
    std::unique_ptr<TriangleBvh> bvh;
    std::map<int, FrameReference> references;
    double referenceSeconds = 0.0;
    std::vector<double> compared;
};

ShadowBench::ShadowBench(int width, int height, int frames, const Settings& base)
    : mState(std::make_unique<State>(width, height, std::max(1, frames), base)) {}

ShadowBench::~ShadowBench() = default;

std::string ShadowBench::device() const {
    return mState->context.description();
}

double ShadowBench::referenceSeconds() const {
    return mState->referenceSeconds;
}

double ShadowBench::comparedPixels() const {
    const std::vector<double>& c = mState->compared;
    double sum = 0.0;
    for (double v : c) {
        sum += v;
    }
    return c.empty() ? 0.0 : sum / double(c.size());
}

ShadowBenchRow ShadowBench::run(const ShadowBenchConfig& config) {
    State& st = *mState;
    Settings timed = st.base;
    timed.change([](Options& o) { o.stats.timing = true; });
    for (const std::string& kv : config.settings()) {
        timed.assign(kv);
    }
    ShadowBenchRow row;
    row.config = config;
    std::vector<double> times, forwardTimes;
    auto record = [&](const FrameSession& s) {
        mClock = s.stats().clock;
        double shadowMs = 0.0, forwardMs = 0.0;
        for (const PassRecord& p : s.stats().passes) {
            if (p.culled || p.milliseconds <= 0.0) {
                continue;
            }
            if (isShadowPass(p.name)) {
                shadowMs += p.milliseconds;
            } else if (p.name == "forward") {
                forwardMs += p.milliseconds; // where the filter's lookups are paid
            }
        }
        times.push_back(shadowMs);
        forwardTimes.push_back(forwardMs);
        row.bytes = std::max(row.bytes, s.stats().shadowBytes);
    };
    // As bench ssr: on a GPU, the timed frames back to back after a warm-up, so
    // the card keeps the clock a drawing viewer keeps it at.
    const bool backToBack = chooseTimerClock() == TimerClock::GpuTimerQuery;
    if (backToBack) {
        FrameSession burst = st.session();
        warmUpGpu(st.frames, st.warmup(), [&](int f) { st.draw(burst, timed, f, nullptr); });
        for (int f = 0; f < st.frames; ++f) {
            st.draw(burst, timed, f, nullptr);
            record(burst);
        }
    }
    FrameSession renderer = st.session();
    double errorSum = 0.0, wrong = 0.0, pixels = 0.0;
    for (int f = 0; f < st.frames; ++f) {
        Readback rb{{"hdr colour", {}}};
        st.draw(renderer, timed, f, &rb);
        if (!backToBack && f >= st.warmup()) {
            record(renderer);
        }
        const State::FrameReference& ref = st.reference(f);
        const std::vector<float>& lit = rb["hdr colour"];
        if (lit.size() != ref.unshadowed.size() || ref.exact.visibility.size() * 4 != lit.size()) {
            continue;
        }
        double framePixels = 0.0;
        for (std::size_t i = 0; i < ref.exact.visibility.size(); ++i) {
            const float exact = ref.exact.visibility[i];
            const double without = luminance(&ref.unshadowed[i * 4]);
            // Only where the sun reaches the surface at all (lit when nothing is in
            // the way) and the reference sees a surface facing it.
            if (exact < 0.0f || without < 1e-3) {
                continue;
            }
            const double factor = std::clamp(luminance(&lit[i * 4]) / without, 0.0, 1.0);
            const double e = std::abs(factor - double(exact));
            errorSum += e;
            wrong += e > 0.5 ? 1.0 : 0.0;
            framePixels += 1.0;
        }
        pixels += framePixels;
        st.compared.push_back(framePixels);
    }
    row.meanError = pixels > 0.0 ? errorSum / pixels : 0.0;
    row.wrongShare = pixels > 0.0 ? wrong / pixels : 0.0;
    row.medianMs = median(times);
    row.forwardMs = median(forwardTimes);
    return row;
}

} // namespace cliphud
