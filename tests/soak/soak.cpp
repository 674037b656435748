// cliphud_soak: the built-in road scene rendered headless for N frames on the built-in drive
// (looped), with SSR and the HUD overlay on, as `cliphud render` draws them, and a live feed
// (the same UDP reader as `--feed udp:PORT`) receiving updates from a sender every frame:
// vehicles moving, one id removed and re-created every 25 frames, a malformed line every 500.
// Checks that OpenGL reports no error in any frame, that the feed's updates arrived, and that,
// after warm-up, neither resident memory (from /proc/self/statm) nor live GL objects grow.
// Exit 0 when all held, 1 otherwise, with one line saying what failed.
//
//   cliphud_soak [--frames N] [--warmup W] [--size WxH] [--rss-slack-mib M] [--inject-leak]
//
// --inject-leak creates one texture per frame and never deletes it: the test that shows the
// soak can fail.
//
// Live GL objects are counted with glIsTexture, glIsBuffer and glIsFramebuffer over every name
// handed out so far, so a texture, buffer or framebuffer leaked per frame shows. Memory may settle
// for a while (driver caches, allocator pools), hence warm-up and a small slack; a leak of one
// small target per frame exceeds it within a few hundred frames.

#include "app/frame/frame_session.h"
#include "app/platform/egl_context.h"
#include "app/tracking/tracking_sources.h"
#include "render/path/default_drive.h"
#include "render/path/path_playback.h"
#include "render/renderer.h"
#include "render/scene/animation.h"
#include "render/scene/road_scenes.h"
#include "render/scene/gpu_scene.h"
#include "render/settings.h"
#include "tests/support/udp_sender.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using namespace cliphud;

double residentMiB() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    long resident = 0;
    statm >> pages >> resident;
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Live textures, buffers and framebuffers: every name below the next one the driver hands out
// that still names an object (names are small integers, so this is cheap).
std::array<int, 3> liveObjects() {
    std::array<GLuint, 3> next{};
    glGenTextures(1, &next[0]);
    glDeleteTextures(1, &next[0]);
    glGenBuffers(1, &next[1]);
    glDeleteBuffers(1, &next[1]);
    glGenFramebuffers(1, &next[2]);
    glDeleteFramebuffers(1, &next[2]);
    std::array<int, 3> live{};
    for (GLuint n = 1; n < next[0]; ++n) {
        live[0] += glIsTexture(n) ? 1 : 0;
    }
    for (GLuint n = 1; n < next[1]; ++n) {
        live[1] += glIsBuffer(n) ? 1 : 0;
    }
    for (GLuint n = 1; n < next[2]; ++n) {
        live[2] += glIsFramebuffer(n) ? 1 : 0;
    }
    return live;
}

// What another program would send on the feed: kFeedObjects vehicles on circles around the
// road, one of them removed and re-created every 25 frames, and now and then a broken line.
// What another program would send on the feed: kFeedObjects vehicles on circles around the
// road, one of them removed and re-created every 25 frames, and now and then a broken line.
constexpr int kFeedObjects = 8;

void sendFeedFrame(cliphud::test::UdpSender& udp, int frame) {
    std::string datagram;
    char line[256];
    for (int k = 0; k < kFeedObjects; ++k) {
        double a = 0.02 * frame + k;
        std::snprintf(line, sizeof line,
                      "{\"id\": \"feed-%d\", \"kind\": \"vehicle\", \"position\": "
                      "[%.3f, 0.8, %.3f]}\n",
                      k, 6.0 * std::cos(a), -20.0 - 15.0 * std::sin(a));
        datagram += line;
    }
    if (frame % 25 == 0) {
        std::snprintf(line, sizeof line, "{\"id\": \"feed-%d\", \"remove\": true}\n",
                      (frame / 25) % kFeedObjects);
        datagram += line;
    }
    if (frame % 500 == 0) {
        datagram += "{\"id\": \"feed-0\", \"position\": [1, 2]}\n";
    }
    // Loopback UDP can drop under load; the check at the end only needs most to arrive.
    udp.send(datagram);
}

int feedObjectsIn(const std::vector<TrackedObject>& objects) {
    return int(std::count_if(objects.begin(), objects.end(),
                             [](const TrackedObject& o) { return o.id.rfind("feed-", 0) == 0; }));
}

int parsePositive(const char* option, const char* text) {
    char* end = nullptr;
    long v = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < 1 || v > 100000000) {
        std::fprintf(stderr, "cliphud_soak: %s: expected a positive integer, got '%s'\n", option,
                     text);
        std::exit(2);
    }
    return int(v);
}

} // namespace

int main(int argc, char** argv) {
    int frames = 10000;
    int warmup = 200;
    int width = 320;
    int height = 180;
    double slackMiB = 8.0;
    bool injectLeak = false;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--inject-leak") {
            injectLeak = true;
            continue;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "cliphud_soak: %s needs a value\n", arg.c_str());
            return 2;
        }
        const char* value = argv[++i];
        if (arg == "--frames") {
            frames = parsePositive("--frames", value);
        } else if (arg == "--warmup") {
            warmup = parsePositive("--warmup", value);
        } else if (arg == "--rss-slack-mib") {
            slackMiB = parsePositive("--rss-slack-mib", value);
        } else if (arg == "--size" && std::sscanf(value, "%dx%d", &width, &height) == 2 &&
                   width > 0 && height > 0) {
        } else {
            std::fprintf(stderr, "cliphud_soak: bad option '%s %s'\n", arg.c_str(), value);
            return 2;
        }
    }
    if (warmup >= frames) {
        std::fprintf(stderr, "cliphud_soak: --warmup must be less than --frames\n");
        return 2;
    }

    EglContext context(width, height);
    Settings settings;
    settings.set("ssr.enabled", "true");
    settings.set("overlay.enabled", "true");
    CameraPath drive = defaultDrivePath();
    drive.loop = true;
    PathPlayback path(drive);
    const double fps = 30.0;
    FeedSpec feedSpec;
    feedSpec.source = FeedSpec::Source::Udp; // port 0: any free one
    Scene road = wetRoadScene();
    const Camera lens = defaultCamera(road);
    auto tracking = std::make_unique<TrackingSources>(road, std::nullopt, feedSpec);
    cliphud::test::UdpSender sender(tracking->feed()->port());
    FrameSession session(std::move(road), HudHook::Mode::Headless, std::move(tracking));
    int framesWithFeedObjects = 0;

    double baseRss = 0.0;
    std::array<int, 3> baseLive{};
    double peakRss = 0.0;
    for (int i = 0; i < frames; ++i) {
        sendFeedFrame(sender, i);
        session.advance(double(i) / fps);
        framesWithFeedObjects += feedObjectsIn(session.tracked()) > 0 ? 1 : 0;
        path.seek(path.evaluator().start() + double(i) / fps);
        path.applyEvents(settings);
        session.draw({path.pose().camera(lens), context.target(), &settings.options()});
        if (injectLeak) {
            GLuint leaked = 0;
            glCreateTextures(GL_TEXTURE_2D, 1, &leaked);
        }
        glFinish();
        GLenum error = glGetError();
        if (error != GL_NO_ERROR) {
            std::fprintf(stderr, "cliphud_soak: frame %d: GL error 0x%04x\n", i, error);
            return 1;
        }
        double rss = residentMiB();
        if (i == warmup) {
            baseRss = rss;
            baseLive = liveObjects();
            std::printf("cliphud_soak: after %d frames: %.1f MiB resident, live textures %d, "
                        "buffers %d, framebuffers %d\n",
                        warmup, rss, baseLive[0], baseLive[1], baseLive[2]);
        } else if (i > warmup) {
            peakRss = std::max(peakRss, rss);
        }
    }
    std::array<int, 3> live = liveObjects();
    double rss = residentMiB();
    std::printf("cliphud_soak: after %d frames: %.1f MiB resident (peak %.1f), live textures %d, "
                "buffers %d, framebuffers %d\n",
                frames, rss, peakRss, live[0], live[1], live[2]);
    std::printf("cliphud_soak: feed: %zu lines read, %zu malformed, feed objects on %d of %d "
                "frames\n",
                session.tracking()->feed()->lines(), session.tracking()->feed()->malformed(),
                framesWithFeedObjects, frames);
    // The reader thread runs beside the frame loop, so the first frames may see nothing yet.
    if (session.tracking()->feed()->lines() < std::size_t(frames) ||
        framesWithFeedObjects < frames / 2) {
        std::fprintf(stderr, "cliphud_soak: the live feed's updates did not arrive\n");
        return 1;
    }
    const char* kinds[3] = {"textures", "buffers", "framebuffers"};
    for (int k = 0; k < 3; ++k) {
        if (live[k] > baseLive[k]) {
            std::fprintf(stderr, "cliphud_soak: live %s grew after warm-up: %d -> %d\n", kinds[k],
                         baseLive[k], live[k]);
            return 1;
        }
    }
    if (rss > baseRss + slackMiB) {
        std::fprintf(stderr,
                     "cliphud_soak: resident memory grew after warm-up: %.1f -> %.1f MiB (slack "
                     "%.0f MiB)\n",
                     baseRss, rss, slackMiB);
        return 1;
    }
    std::printf("cliphud_soak: %d frames, no GL error, memory and GL objects flat\n", frames);
    return 0;
}
