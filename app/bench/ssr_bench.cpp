#include "app/bench/ssr_bench.h"

#include "app/bench/gpu_warm_up.h"
#include "app/bench/median.h"
#include "app/bench/pass_samples.h"
#include "app/bench/temporal_metrics.h"
#include "app/frame/frame_session.h"
#include "app/io/png_file.h"
#include "app/platform/egl_context.h"
#include "render/gl/readback.h"
#include "render/graph/pass_timer.h"
#include "render/passes/forward_pass.h"
#include "render/renderer.h"
#include "render/scene/road_scenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

namespace cliphud {
namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

using Readback = std::map<std::string, std::vector<float>>;

// Readbacks are GL order (bottom row first), Images and masks top row first.
std::size_t glIndex(int x, int y, int width, int height) {
    return (std::size_t(height - 1 - y) * std::size_t(width) + std::size_t(x)) * 4;
}

// A full-size pixel's texel in a target of another size (half-resolution traces).
float sampleScaled(const std::vector<float>& data, int x, int y, int width, int height,
                   int dataWidth, int dataHeight, int channel) {
    const int sx = std::min(dataWidth - 1, x * dataWidth / width);
    const int gy = std::min(dataHeight - 1, (height - 1 - y) * dataHeight / height);
    return data[(std::size_t(gy) * std::size_t(dataWidth) + std::size_t(sx)) * 4 +
                std::size_t(channel)];
}

struct FrameReference {
    Image planar;
    std::vector<float> depth; // the scene's depth, GL readback: follows pixels between frames
    glm::mat4 viewProj{1.0f};
    glm::vec3 eye{0.0f};
    PixelMask reflective;     // on the mirror plane, reflecting
    PixelMask reflectsObject; // ... and the reference shows an object there, not sky
    PixelMask onScreen;       // ... and that object is visible on screen
};

// The result, the reference and |result - reference| x 4 on the pixels whose reflected object
// is on screen (the rest dimmed), so a reader can see where a row's error comes from.
void writeRowImages(const std::string& dir, const std::string& name, const Image& result,
                    const FrameReference& ref) {
    std::string slug;
    for (char c : name) {
        slug += std::isalnum(static_cast<unsigned char>(c)) ? c : (c == '.' ? 'p' : '_');
    }
    Image error = result;
    for (std::size_t i = 0; i < ref.onScreen.on.size(); ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
            const int e =
                std::abs(int(result.pixels[i * 4 + c]) - int(ref.planar.pixels[i * 4 + c])) * 4;
            error.pixels[i * 4 + c] =
                std::uint8_t(ref.onScreen.on[i] ? std::min(255, e) : result.pixels[i * 4 + c] / 5);
        }
    }
    writePng(dir + "/" + slug + "_result.png", result);
    writePng(dir + "/" + slug + "_reference.png", ref.planar);
    writePng(dir + "/" + slug + "_error.png", error);
}

bool isSsrPass(const std::string& name) {
    return name.rfind("ssr-", 0) == 0 || name == "hiz-build" || name == "forward-planar";
}

} // namespace

std::vector<std::string> SsrBenchConfig::settings() const {
    std::vector<std::string> s{std::string("ssr.method=") + settingWord(method)};
    if (method == SsrMethod::Planar) {
        return s;
    }
    s.push_back("ssr.maxSteps=" + std::to_string(steps));
    s.push_back("ssr.stepSize=" + number(stepSize));
    s.push_back("ssr.stride=" + number(stride));
    s.push_back("ssr.thickness=" + number(thickness));
    // Every row names its resolution, so the grid does not move with the default.
    s.push_back(variant == "half" ? "ssr.resolution=half" : "ssr.resolution=full");
    if (variant == "fragment") {
        s.push_back("ssr.stage=fragment");
    } else if (variant == "previous") {
        s.push_back("ssr.source=previous");
        s.push_back("ssr.reprojection=false");
    } else if (variant == "previous+reprojection") {
        s.push_back("ssr.source=previous");
        s.push_back("ssr.reprojection=true");
    }
    return s;
}

std::vector<SsrBenchConfig> ssrBenchGrid() {
    std::vector<SsrBenchConfig> grid;
    auto add = [&](SsrMethod method, int steps, float stepSize, float stride, float thickness,
                   std::string variant = "") {
        SsrBenchConfig c;
        c.method = method;
        c.variant = std::move(variant);
        c.steps = steps;
        c.stepSize = stepSize;
        c.stride = stride;
        c.thickness = thickness;
        char name[128];
        if (c.method == SsrMethod::Planar) {
            std::snprintf(name, sizeof name, "planar (reference)");
        } else if (c.method == SsrMethod::Dda) {
            std::snprintf(name, sizeof name, "dda %d stride %g thick %g", steps, stride, thickness);
        } else if (c.method == SsrMethod::HiZ) {
            std::snprintf(name, sizeof name, "hiz %d thick %g", steps, thickness);
        } else {
            std::snprintf(name, sizeof name, "%s %d step %g thick %g", settingWord(c.method), steps,
                          stepSize, thickness);
        }
        c.name = name;
        if (!c.variant.empty()) {
            c.name += ", " + c.variant;
        }
        grid.push_back(c);
    };
    add(SsrMethod::Planar, 0, 0, 0, 0);
    for (int steps : {16, 32, 64, 128, 256}) {
        for (float stepSize : {0.25f, 0.5f, 1.0f}) {
            add(SsrMethod::Linear, steps, stepSize, 1, 0.6f);
        }
    }
    for (float thickness : {0.2f, 2.0f}) {
        add(SsrMethod::Linear, 64, 0.5f, 1, thickness);
    }
    for (int steps : {16, 32, 64, 128}) {
        for (float stepSize : {0.5f, 1.0f}) {
            add(SsrMethod::Refine, steps, stepSize, 1, 0.6f);
        }
    }
    for (int steps : {32, 64, 128, 256}) {
        for (float stride : {1.0f, 2.0f, 4.0f, 8.0f}) {
            add(SsrMethod::Dda, steps, 0.5f, stride, 0.6f);
        }
    }
    for (float thickness : {0.2f, 2.0f}) {
        add(SsrMethod::Dda, 128, 0.5f, 4, thickness);
    }
    for (int steps : {16, 32, 64, 128}) {
        for (float thickness : {0.2f, 0.6f, 2.0f}) {
            add(SsrMethod::HiZ, steps, 0.5f, 1, thickness);
        }
    }
    for (const char* variant : {"half", "fragment"}) {
        add(SsrMethod::Linear, 64, 0.5f, 1, 0.6f, variant);
        add(SsrMethod::Dda, 128, 0.5f, 4, 0.6f, variant);
        add(SsrMethod::HiZ, 64, 0.5f, 1, 0.6f, variant);
    }
    for (const char* variant : {"previous", "previous+reprojection"}) {
        add(SsrMethod::Linear, 64, 0.5f, 1, 0.6f, variant);
        add(SsrMethod::Dda, 128, 0.5f, 4, 0.6f, variant);
    }
    return grid;
}

Camera ssrBenchCamera(const Scene& scene, int frame) {
    // Driving at 12 m/s (0.4 m per frame at 30 fps) with a slow pan: what a driving camera does,
    // and what makes last frame's copies (ssr.source=previous) go wrong.
    Camera c = defaultCamera(scene);
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    const float yaw = glm::radians(0.5f) * float(frame);
    const glm::vec3 turned{forward.x * std::cos(yaw) - forward.z * std::sin(yaw), forward.y,
                           forward.x * std::sin(yaw) + forward.z * std::cos(yaw)};
    c.eye += glm::vec3(0.0f, 0.0f, -0.4f) * float(frame);
    c.target = c.eye + turned * 10.0f;
    return c;
}

struct SsrBench::State {
    State(int w, int h, int f, const Settings& b)
        : context(w, h), scene(wetRoadScene()), width(w), height(h), frames(f), base(b) {}

    // A frame session of its own for each role (timed, step-counting, reference): each keeps
    // its renderer's history in step with its own frames.
    FrameSession session() const { return FrameSession(scene, HudHook::Mode::Headless); }

    Image render(FrameSession& session, const Settings& settings, int frame, Readback* readback) {
        draw(session, settings, frame, readback);
        RenderTarget t = context.target();
        return gl::readPixels(t.framebuffer, t.width, t.height);
    }

    void draw(FrameSession& session, const Settings& settings, int frame, Readback* readback) {
        session.draw(
            {ssrBenchCamera(scene, frame), context.target(), &settings.options(), {}, readback});
    }

    int warmup() const { return std::min(3, frames - 1); }

    // The still camera's frames: the first timed frame's pose held for kStillFrames frames, the
    // images of one session (so ssr.source=previous feeds each into the next).
    double stillFlickerOf(const Settings& settings) {
        FrameSession held = session();
        std::vector<Image> images;
        for (int k = 0; k < kStillFrames; ++k) {
            images.push_back(render(held, settings, warmup(), nullptr));
        }
        return stillFlicker(images, reference(warmup()).reflective);
    }
    ReprojectedChange changeBetween(const Image& earlier, int e, const Image& later, int l) {
        const FrameReference& a = reference(e);
        const FrameReference& b = reference(l);
        if (a.depth.empty() || b.depth.empty()) {
            return {};
        }
        return reprojectedChange({&earlier, &a.depth, &a.reflective, a.viewProj, a.eye},
                                 {&later, &b.depth, &b.reflective, b.viewProj, b.eye});
    }

    // The planar reference of frame f and the masks it defines.
    const FrameReference& reference(int f) {
        auto found = references.find(f);
        if (found != references.end()) {
            return found->second;
        }
        Settings s = base;
        s.change([](Options& o) {
            o.ssr.method = SsrMethod::Planar;
            o.ssr.debug = SsrDebug::None;
        });
        // Single-sampled, so its depth and normals can be read back for the masks; MSAA rows
        // are compared with the same exact reference.
        s.change([](Options& o) { o.render.msaa = 1; });
        Readback rb{{"depth", {}}, {"planar depth", {}}, {"normal+roughness", {}}};
        FrameSession renderer = session();
        FrameReference ref;
        ref.planar = render(renderer, s, f, &rb);
        const std::vector<float>& depth = rb["depth"];
        ref.depth = depth;
        const std::vector<float>& mirrored = rb["planar depth"];
        const std::vector<float>& normals = rb["normal+roughness"];
        ref.reflective = ref.reflectsObject = ref.onScreen = PixelMask(width, height);
        if (depth.empty() || mirrored.empty() || normals.empty()) {
            return references[f] = ref; // no reflective surface on screen
        }
        const Camera cam = ssrBenchCamera(scene, f);
        const float aspect = float(width) / float(height);
        const glm::mat4 proj = cam.projection(aspect);
        const glm::mat4 viewProj = proj * cam.view();
        const glm::mat4 invViewProj = glm::inverse(viewProj);
        ref.viewProj = viewProj;
        ref.eye = cam.eye;
        const float planeHeight = reflectionPlaneHeight(scene, s.options().ssr.roughnessCutoff);
        const glm::mat4 invMirrored = glm::inverse(viewProj * mirrorAboutHeight(planeHeight));
        const float cutoff = s.options().ssr.roughnessCutoff;
        auto unproject = [&](const glm::mat4& inv, int x, int y, float d) {
            glm::vec4 ndc{(float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                          1.0f - (float(y) + 0.5f) / float(height) * 2.0f, d * 2.0f - 1.0f, 1.0f};
            glm::vec4 w = inv * ndc;
            return glm::vec3(w) / w.w;
        };
        const glm::vec3 forward = glm::normalize(cam.target - cam.eye);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const std::size_t g = glIndex(x, y, width, height);
                const std::size_t m = std::size_t(y) * std::size_t(width) + std::size_t(x);
                const float d = depth[g];
                if (d >= 1.0f || normals[g + 2] >= cutoff || normals[g + 3] <= 0.0f) {
                    continue;
                }
                const glm::vec3 world = unproject(invViewProj, x, y, d);
                if (std::abs(world.y - planeHeight) >= 0.02f) {
                    continue;
                }
                ref.reflective.on[m] = 1;
                const float md = mirrored[g];
                if (md >= 1.0f) {
                    continue; // the reference shows sky here
                }
                ref.reflectsObject.on[m] = 1;
                // The reflected object's world point, seen by the camera?
                const glm::vec3 hit = unproject(invMirrored, x, y, md);
                const glm::vec4 clip = viewProj * glm::vec4(hit, 1.0f);
                if (clip.w <= 0.0f) {
                    continue;
                }
                const glm::vec3 ndc = glm::vec3(clip) / clip.w;
                if (std::abs(ndc.x) > 1.0f || std::abs(ndc.y) > 1.0f || std::abs(ndc.z) > 1.0f) {
                    continue;
                }
                const int hx = std::min(width - 1, int((ndc.x * 0.5f + 0.5f) * float(width)));
                const int hy = std::min(height - 1, int((0.5f - ndc.y * 0.5f) * float(height)));
                const float seenDepth = depth[glIndex(hx, hy, width, height)];
                const glm::vec3 seen = unproject(invViewProj, hx, hy, seenDepth);
                const float hitDistance = glm::dot(hit - cam.eye, forward);
                const float seenDistance = glm::dot(seen - cam.eye, forward);
                if (seenDepth < 1.0f &&
                    std::abs(hitDistance - seenDistance) < 0.02f * hitDistance + 0.1f) {
                    ref.onScreen.on[m] = 1;
                }
            }
        }
        return references[f] = ref;
    }

    EglContext context;
    Scene scene;
    int width;
    int height;
    int frames;
    Settings base;
    std::string imagesDir;
    std::map<int, FrameReference> references;
};

SsrBench::SsrBench(int width, int height, int frames, const Settings& base)
    : mState(std::make_unique<State>(width, height, frames, base)) {}

SsrBench::~SsrBench() = default;

void SsrBench::writeImagesTo(const std::string& dir) {
    mState->imagesDir = dir;
}

std::string SsrBench::device() const {
    return mState->context.description();
}

int SsrBench::timedFrames() const {
    return mState->frames - mState->warmup();
}

double SsrBench::reflectivePixelsPerFrame() const {
    double sum = 0.0;
    for (const auto& [f, r] : mState->references) {
        sum += double(r.reflective.count());
    }
    return mState->references.empty() ? 0.0 : sum / double(mState->references.size());
}

double SsrBench::onScreenPixelsPerFrame() const {
    double sum = 0.0;
    for (const auto& [f, r] : mState->references) {
        sum += double(r.onScreen.count());
    }
    return mState->references.empty() ? 0.0 : sum / double(mState->references.size());
}

SsrBenchRow SsrBench::run(const SsrBenchConfig& config) {
    State& st = *mState;
    Settings timed = st.base;
    timed.change([](Options& o) { o.stats.timing = true; });
    for (const std::string& kv : config.settings()) {
        timed.assign(kv);
    }
    Settings counting = timed;
    counting.change([](Options& o) {
        o.stats.timing = false;
        o.ssr.debug = SsrDebug::Steps;
    });
    FrameSession renderer = st.session();
    FrameSession counter = st.session();
    const bool planar = config.method == SsrMethod::Planar;
    std::vector<double> times, psnrs, onScreenPsnrs, hitPsnrs, ssims, errors, coverages, fetches;
    std::vector<double> changes, changesP99;
    Image previous; // the last frame's image, for its change into this one
    PassSamples passTimes;
    // The SSR passes' times of the frame `renderer` just drew, unless it is a warm-up frame
    // (shader compilation and the first history frame).
    auto recordTimes = [&](const FrameSession& r, int f) {
        mClock = r.stats().clock;
        if (f < st.warmup()) {
            return;
        }
        double ms = 0.0;
        for (const PassRecord& p : r.stats().passes) {
            if (p.culled || !isSsrPass(p.name) || p.milliseconds <= 0.0) {
                continue;
            }
            ms += p.milliseconds;
            passTimes.add(p.name, p.milliseconds);
        }
        times.push_back(ms);
    };
    // On a GPU the timed frames are drawn back to back first, after a warm-up (gpu_warm_up.h),
    // with nothing read back and no metric computed between them. llvmpipe's clock is the
    // CPU's: its frames are timed as they come.
    const bool timeBackToBack = chooseTimerClock() == TimerClock::GpuTimerQuery;
    if (timeBackToBack) {
        FrameSession burst = st.session();
        warmUpGpu(st.frames, st.warmup(), [&](int f) { st.draw(burst, timed, f, nullptr); });
        for (int f = 0; f < st.frames; ++f) {
            st.draw(burst, timed, f, nullptr);
            recordTimes(burst, f);
        }
    }
    for (int f = 0; f < st.frames; ++f) {
        Readback rb{{"ssr reflection", {}}};
        Image img = st.render(renderer, timed, f, &rb);
        Readback steps{{"ssr steps", {}}};
        if (!planar) {
            st.render(counter, counting, f, &steps); // keeps its own history in step
        }
        if (!timeBackToBack) {
            recordTimes(renderer, f);
        }
        if (f < st.warmup()) {
            continue;
        }
        const FrameReference& ref = st.reference(f);
        if (f > st.warmup()) {
            const ReprojectedChange change = st.changeBetween(previous, f - 1, img, f);
            if (change.pixels > 0) {
                changes.push_back(change.mean);
                changesP99.push_back(change.p99);
            }
        }
        previous = img;
        if (!st.imagesDir.empty() && f == st.frames - 1) {
            writeRowImages(st.imagesDir, config.name, img, ref);
        }
        if (ref.reflective.count() == 0) {
            continue;
        }
        psnrs.push_back(psnr(img, ref.planar, ref.reflective));
        ssims.push_back(ssim(img, ref.planar, ref.reflective));
        errors.push_back(meanAbsError(img, ref.planar, ref.reflective));
        if (ref.onScreen.count() > 0) {
            onScreenPsnrs.push_back(psnr(img, ref.planar, ref.onScreen));
        }
        const std::vector<float>& refl = rb["ssr reflection"];
        const std::vector<float>& stepData = steps["ssr steps"];
        // Full size, also at half resolution: ssr-resolve makes the reflection and counts each
        // pixel's share of the half-resolution ray plus its own reads.
        const int reflW = refl.empty() ? 0 : st.width;
        const int reflH = st.height;
        std::size_t objects = 0, hits = 0, reflective = 0;
        double stepSum = 0.0;
        PixelMask fullHits(st.width, st.height);
        for (int y = 0; y < st.height; ++y) {
            for (int x = 0; x < st.width; ++x) {
                const std::size_t m = std::size_t(y) * std::size_t(st.width) + std::size_t(x);
                if (ref.reflectsObject.on[m]) {
                    ++objects;
                    const float confidence =
                        planar      ? 1.0f
                        : reflW > 0 ? sampleScaled(refl, x, y, st.width, st.height, reflW, reflH, 3)
                                    : 0.0f;
                    hits += confidence > 0.0f;
                    fullHits.on[m] = ref.onScreen.on[m] && confidence >= 0.999f;
                }
                if (ref.reflective.on[m] && !stepData.empty() && reflW > 0) {
                    ++reflective;
                    stepSum += sampleScaled(stepData, x, y, st.width, st.height, reflW, reflH, 0);
                }
            }
        }
        if (objects > 0) {
            coverages.push_back(double(hits) / double(objects));
        }
        if (fullHits.count() > 0) {
            hitPsnrs.push_back(psnr(img, ref.planar, fullHits));
        }
        // The steps target holds steps / maxSteps.
        fetches.push_back(reflective ? stepSum / double(reflective) * config.steps : 0.0);
    }
    Settings still = timed;
    still.change([](Options& o) { o.stats.timing = false; });
    SsrBenchRow row;
    row.config = config;
    row.stillFlicker = st.stillFlickerOf(still);
    row.driveChange = median(changes);
    row.driveChangeP99 = median(changesP99);
    row.medianMs = median(times);
    row.psnr = median(psnrs);
    row.psnrOnScreen = median(onScreenPsnrs);
    row.psnrHits = median(hitPsnrs);
    row.ssim = median(ssims);
    row.meanError = median(errors);
    row.coverage = median(coverages);
    row.fetches = median(fetches);
    row.passMs = passTimes.medians();
    return row;
}

} // namespace cliphud
