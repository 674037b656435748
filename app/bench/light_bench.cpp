#include "app/bench/light_bench.h"

#include "app/bench/median.h"
#include "app/bench/image_metrics.h"
#include "app/frame/frame_session.h"
#include "app/io/png_file.h"
#include "app/platform/egl_context.h"
#include "render/gl/readback.h"
#include "render/scene/lamp_road.h"
#include "render/settings.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace cliphud {
namespace {

Settings benchSettings(bool clustered) {
    Settings s;
    s.change([&](Options& o) {
        o.stats.timing = true;
        o.lights.clusterThreshold = clustered ? 1 : 1000000;
    });
    return s;
}

struct Drawn {
    std::vector<float> hdr;
    Image image;
};

} // namespace

struct LightBench::State {
    State(int w, int h, int f) : context(w, h), width(w), height(h), frames(f) {}
    int warmup() const { return std::min(3, frames - 1); }
    EglContext context;
    int width;
    int height;
    int frames;
    std::string imagesDir;
};

LightBench::LightBench(int width, int height, int frames)
    : mState(std::make_unique<State>(width, height, std::max(frames, 2))) {}

LightBench::~LightBench() = default;

void LightBench::writeImagesTo(const std::string& dir) {
    mState->imagesDir = dir;
}

std::string LightBench::device() const {
    return mState->context.description();
}

int LightBench::width() const {
    return mState->width;
}

int LightBench::height() const {
    return mState->height;
}

int LightBench::timedFrames() const {
    return mState->frames - mState->warmup();
}

std::vector<LightBenchRow> LightBench::run(int lamps) {
    State& st = *mState;
    FrameSession session(lampRoadScene(lamps), HudHook::Mode::Headless);
    const bool backToBack = chooseTimerClock() == TimerClock::GpuTimerQuery;
    std::vector<LightBenchRow> rows;
    Drawn last[2];
    for (const bool clustered : {true, false}) {
        session.resetRenderer();
        const Settings settings = benchSettings(clustered);
        auto draw = [&](int f, std::map<std::string, std::vector<float>>* rb) {
            session.draw({lampRoadCamera(f), st.context.target(), &settings.options(), {}, rb});
        };
        if (backToBack) {
            const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
            for (int f = 0; std::chrono::steady_clock::now() < until || f < st.warmup(); ++f) {
                draw(f % st.frames, nullptr);
            }
        } else {
            for (int f = 0; f < st.warmup(); ++f) {
                draw(f, nullptr);
            }
        }
        std::vector<double> frame, forward, cull;
        for (int f = st.warmup(); f < st.frames; ++f) {
            draw(f, nullptr);
            mClock = session.stats().clock;
            double sum = 0.0, fwd = 0.0, lc = 0.0;
            for (const PassRecord& p : session.stats().passes) {
                if (p.culled || p.milliseconds < 0.0) {
                    continue;
                }
                sum += p.milliseconds;
                fwd += p.name == "forward" ? p.milliseconds : 0.0;
                lc += p.name == "light-cull" ? p.milliseconds : 0.0;
            }
            frame.push_back(sum);
            forward.push_back(fwd);
            cull.push_back(lc);
        }
        LightBenchRow row;
        row.lamps = lamps;
        row.clustered = clustered;
        row.cullRan = session.plan().runs("light-cull");
        row.frameMs = median(frame);
        row.forwardMs = median(forward);
        row.cullMs = median(cull);
        row.lightBytes = session.stats().lightBufferBytes;
        row.clusterBytes = session.stats().clusterBufferBytes;
        // The last frame again, read back, for the comparison.
        std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
        draw(st.frames - 1, &rb);
        const RenderTarget t = st.context.target();
        last[clustered ? 0 : 1] = {rb["hdr colour"],
                                   gl::readPixels(t.framebuffer, t.width, t.height)};
        rows.push_back(row);
    }
    const Drawn& c = last[0];
    if (!st.imagesDir.empty()) {
        writePng(st.imagesDir + "/lights_" + std::to_string(lamps) + ".png", c.image);
    }
    const Drawn& p = last[1];
    double brightest = 1e-12, worst = 0.0;
    for (float v : p.hdr) {
        brightest = std::max(brightest, double(v));
    }
    for (std::size_t i = 0; i < std::min(c.hdr.size(), p.hdr.size()); ++i) {
        worst = std::max(worst, std::abs(double(c.hdr[i]) - double(p.hdr[i])));
    }
    PixelMask all(p.image.width, p.image.height);
    std::fill(all.on.begin(), all.on.end(), std::uint8_t(1));
    rows[0].maxRelativeDifference = worst / brightest;
    rows[0].psnr = psnr(c.image, p.image, all);
    rows[1].psnr = kPsnrIdentical;
    return rows;
}

} // namespace cliphud
