// `cliphud render [SCENE] --out DIR`: headless frames to numbered PNG files, no display needed.

#include "app/cli/command_line.h"
#include "app/cli/environment_choice.h"
#include "app/cli/frame_range.h"
#include "app/cli/scene_choice.h"
#include "app/cli/progress_bar.h"
#include "app/cli/setting_overrides.h"
#include "app/io/stats_file.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "app/io/path_file.h"
#include "app/io/png_file.h"
#include "app/io/scene_file.h"
#include "app/io/video_file.h"
#include "app/platform/egl_context.h"
#include "app/frame/frame_session.h"
#include "app/io/markers_file.h"
#include "app/tracking/tracking_sources.h"
#include "app/viewer/ego_camera.h"
#include "render/gl/debug_output.h"
#include "render/gl/readback.h"
#include "render/path/path_playback.h"
#include "render/log.h"
#include "render/renderer.h"
#include "render/view_framing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace cliphud {
namespace {

// view.* turn the framed view only: say so when they were set and another camera is used.
void warnUnusedViewSettings(const Options& options, const std::string& cameraInstead) {
    const ViewOptions defaults;
    const ViewOptions& v = options.view;
    if (v.yaw == defaults.yaw && v.pitch == defaults.pitch && v.distance == defaults.distance) {
        return;
    }
    logWarning("view.yaw, view.pitch and view.distance turn the framed view only; this render "
               "uses " +
               cameraInstead + " (--camera frame frames the scene's bounds instead)");
}

} // namespace

int runRender(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud render", "[SCENE]",
        "Renders frames headless (EGL, no window system) into DIR/frame_NNNNN.png.\n"
        "Without SCENE, renders the built-in road scene from its default camera.\n"
        "With --path, the camera follows a camera path (its events change settings on the\n"
        "way) on a fixed time step of 1/fps; --frames defaults to the whole path.",
        withTrackingOptions(withEnvironmentOption(withSceneChoiceOptions(
            {{"out", "DIR",
              "folder for the PNG files (created if missing); without it, with --stats or "
              "--markers, "
              "no images are written"},
             {"size", "WxH", "image size in pixels (default 1280x720)"},
             {"frames", "N", "number of frames to render (default 1, or the whole --path)"},
             {"range", "FIRST:END",
              "render only frames FIRST to END-1 of the run (FIRST: to its end), exactly as the "
              "whole run draws them: a long path split over many machines"},
             {"path", "PATH",
              "camera path: FILE.json, 'default' (the built-in drive), 'scene' or "
              "'scene:N' (a camera animated in the scene)"},
             {"video", "FILE.mp4", "also encode the frames into a video with ffmpeg"},
             {"camera", "N|frame|ego",
              "index of the scene camera to use (default: the first placed by a node), "
              "'frame': the framed three-quarter view of the bounds, turned by the view.* "
              "settings (the default view of a file without a camera), or 'ego': ride the "
              "feed's host vehicle at the driver's eye (the default camera until it appears)"},
             {"fps", "N", "scene clock steps per second between frames (default 30)"},
             {"set", "KEY=VALUE", "change a setting (repeatable); see 'cliphud info --settings'"},
             {"stats", "FILE.json", "write per-frame passes, times and target memory"},
             {"markers", "FILE.jsonl",
              "write every tracked object's HUD state per frame (README: HUD overlay)"}}))),
        1);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    // Without --out nothing is read back or written: a run for its --stats or --markers alone
    // (per-pass times along a path without a PNG encoder between frames keeping the GPU idle).
    const bool writeImages = cl.has("out");
    if (!writeImages && !cl.has("stats") && !cl.has("markers")) {
        throw UsageError("cliphud render: --out DIR is required (or --stats/--markers alone, to "
                         "render without writing images)");
    }
    if (!writeImages && cl.has("video")) {
        throw UsageError("cliphud render: --video needs --out DIR for its frames");
    }
    Size size = parseSize("size", cl.valueOr("size", "1280x720"));
    int fps = parseInt("fps", cl.valueOr("fps", "30"), 1, 1000);
    int frames = cl.has("frames") ? parseInt("frames", cl.value("frames"), 1, 1000000) : 1;
    std::optional<FrameRange> range;
    if (cl.has("range")) {
        range = parseFrameRange(cl.value("range"));
        if (cl.has("video")) {
            throw UsageError("cliphud render: --video encodes a whole run; with --range, encode "
                             "the frames of all the ranges once they are together");
        }
    }
    std::string ffmpeg;
    if (cl.has("video")) {
        ffmpeg = findFfmpeg();
        if (ffmpeg.empty()) {
            throw OutputError("--video: ffmpeg is not installed (on Debian: apt-get install "
                              "ffmpeg); render without --video for the PNG frames alone");
        }
    }
    if (cl.has("path") && cl.has("camera")) {
        throw UsageError("cliphud render: give --path or --camera, not both");
    }
    Settings settings;
    applySettingOverrides(settings, cl.values("set"));
    applyAnimationOption(cl, settings);
    // Read before the scene, a window or a context: a bad image fails fast with exit code 3.
    const std::shared_ptr<const FloatImage> environment = applyEnvironmentOption(cl, settings);
    std::optional<std::string> statsPath;
    if (cl.has("stats")) {
        statsPath = cl.value("stats");
        settings.change([](Options& o) { o.stats.timing = true; });
    }
    std::optional<std::string> scenePath;
    if (!cl.positionals().empty()) {
        scenePath = cl.positionals()[0];
    }

    Scene scene = loadScene(scenePath, sceneLoadOptions(cl));
    applyVariantOption(cl, scene, settings);
    checkSceneChoices(scene, settings.options());
    auto tracking =
        std::make_unique<TrackingSources>(scene, cl, FeedClock::Scene); // --tracks, --feed
    const float aspect = float(size.width) / float(size.height);
    Camera camera = defaultCamera(scene, aspect, settings.options().view);
    int cameraIndex = defaultCameraIndex(scene);
    const bool framed = cl.has("camera") && cl.value("camera") == "frame";
    const bool rideEgo = cl.has("camera") && cl.value("camera") == "ego";
    if (rideEgo && !cl.has("feed")) {
        throw UsageError("--camera ego: rides the host vehicle of a --feed (an OSI feed's "
                         "host_vehicle_id); there is no --feed");
    }
    if (framed) {
        cameraIndex = -1;
        camera = framedView(scene.bounds(), aspect, settings.options().view);
    } else if (cl.has("camera") && !rideEgo) {
        int index = parseInt("camera", cl.value("camera"), 0, 1 << 20);
        if (std::size_t(index) >= scene.cameras.size()) {
            throw UsageError("--camera: the scene has " + std::to_string(scene.cameras.size()) +
                             " cameras, there is no camera " + std::to_string(index));
        }
        if (scene.cameras[std::size_t(index)].node < 0) {
            throw UsageError("--camera: camera " + std::to_string(index) +
                             " is not placed by any node of the scene");
        }
        cameraIndex = index;
        camera = cameraFromScene(scene, index);
    }
    if (cameraIndex >= 0 && !cl.has("path") && !rideEgo) {
        warnUnusedViewSettings(settings.options(),
                               "the scene's camera " + std::to_string(cameraIndex));
    }

    std::optional<PathPlayback> path;
    if (cl.has("path")) {
        warnUnusedViewSettings(settings.options(), "the camera path");
        path.emplace(resolvePath(cl.value("path"), scene));
        if (int lens = pathSceneCamera(cl.value("path"), scene); lens >= 0) {
            camera = cameraFromScene(scene, lens); // an orthographic camera plays orthographic
        }
        path->setPlaying(false); // seeked to each frame's time instead
        if (!cl.has("frames")) {
            frames = path->frameCount(fps);
        }
    }

    if (range && !cl.has("frames") && !cl.has("path") && !range->end) {
        throw UsageError("--range " + cl.value("range") +
                         ": a run without --path or --frames has no end; give END");
    }
    if (range && (cl.has("frames") || cl.has("path"))) {
        range = clampFrameRange(*range, frames);
    }
    // Frames before the range are stepped, not drawn: the scene clock, feed, path events and the
    // HUD's hysteresis pass through them as in the whole run. A frame whose image the next one
    // reads (FrameSession::feedsNextFrame) is drawn and not written.
    const int first = range ? range->first : 0;
    const int end = range ? *range->end : frames;
    frames = end - first;

    std::filesystem::path out = writeImages ? cl.value("out") : std::string();
    if (writeImages) {
        std::error_code ec;
        std::filesystem::create_directories(out, ec);
        if (ec || !std::filesystem::is_directory(out)) {
            throw OutputError(out.string() + ": cannot create the output folder" +
                              (ec ? ": " + ec.message() : ""));
        }
    }

    EglContext context(size.width, size.height);
    FrameSession session(std::move(scene), HudHook::Mode::Headless, std::move(tracking));
    session.setEnvironmentFile(environment);
    std::optional<MarkersFile> markers;
    if (cl.has("markers")) {
        markers.emplace(cl.value("markers"));
    }
    std::optional<StatsFile> stats;
    if (statsPath) {
        stats.emplace(*statsPath, context.description());
    }
    std::optional<ProgressBar> progress;
    if (frames > 1) {
        progress.emplace(frames, "render");
    }
    bool egoSeen = false;
    for (int i = 0; i < end; ++i) {
        const RenderTarget target = context.target();
        const double seconds = double(i) / double(fps);
        session.advance(seconds, settings.options().scene.animation, settings.options().tracking);
        FrameView view{camera, target, &settings.options()};
        if (cameraIndex >= 0) {
            view.camera = cameraFromScene(session.scene(), cameraIndex); // follows its node
        }
        if (path) {
            // Path time from the frame number alone, so two runs give the same images.
            path->seek(path->evaluator().start() + double(i) / double(fps) * path->speed());
            path->applyEvents(settings);
            view.camera = path->pose().camera(camera);
        }
        if (rideEgo) {
            const TrackingSources* sources = session.tracking();
            if (const TrackedObject* ego = sources ? sources->registry().ego() : nullptr) {
                view.camera = egoCamera(*ego, view.camera);
                egoSeen = true;
            }
        }
        if (i < first) {
            if (FrameSession::feedsNextFrame(settings.options())) {
                session.draw(view);
            } else {
                session.step(view, markers.has_value());
            }
            continue;
        }
        session.draw(view);
        if (markers) {
            markers->write(i, seconds, session.tracked(), session.markers());
        }
        if (stats) {
            stats->add(session.stats(), settings);
        }
        gl::checkErrors("render");
        if (gl::errorCount() > 0) {
            throw std::runtime_error("OpenGL reported errors while rendering frame " +
                                     std::to_string(i));
        }
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", i);
        if (writeImages) {
            writePng(out / name, gl::readPixels(target.framebuffer, target.width, target.height));
        } else {
            glFinish(); // the frame is done before the next is recorded, as a readback ensures
        }
        if (progress) {
            progress->step(writeImages ? std::string(name) : "frame " + std::to_string(i));
        }
    }
    progress.reset();
    if (rideEgo && !egoSeen) {
        logWarning("--camera ego: the feed named no host vehicle in " + std::to_string(frames) +
                   " frames; the default camera was used");
    }
    if (stats) {
        stats->write();
    }
    if (markers) {
        markers->finish();
    }
    const std::string which =
        range ? std::to_string(first) + " to " + std::to_string(end - 1) + ", " : "";
    if (writeImages) {
        std::printf("wrote %d frame%s (%s%dx%d) to %s\nrenderer: %s\n", frames,
                    frames == 1 ? "" : "s", which.c_str(), size.width, size.height,
                    out.string().c_str(), context.description().c_str());
    } else {
        std::printf("rendered %d frame%s (%s%dx%d), no images written (no --out)\nrenderer: %s\n",
                    frames, frames == 1 ? "" : "s", which.c_str(), size.width, size.height,
                    context.description().c_str());
    }
    if (cl.has("video")) {
        encodeVideo(ffmpeg, out, fps, cl.value("video"));
        std::printf("wrote %s\n", cl.value("video").c_str());
    }
    return kExitOk;
}

} // namespace cliphud
