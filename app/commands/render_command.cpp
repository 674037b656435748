// `cliphud render [SCENE] --out DIR`: headless frames to numbered PNG files, no display needed.

#include "app/cli/command_line.h"
#include "app/cli/setting_overrides.h"
#include "app/io/stats_file.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "app/io/png_file.h"
#include "app/io/scene_file.h"
#include "app/platform/egl_context.h"
#include "app/commands/hud_hook.h"
#include "app/io/markers_file.h"
#include "app/tracking/tracking_sources.h"
#include "render/gl/debug_output.h"
#include "render/gl/readback.h"
#include "render/renderer.h"
#include "render/scene/animation.h"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace cliphud {

int runRender(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud render", "[SCENE]",
        "Renders frames headless (EGL, no window system) into DIR/frame_NNNNN.png.\n"
        "Without SCENE, renders the built-in road scene from its default camera.",
        {{"out", "DIR", "folder for the PNG files (created if missing)"},
         {"size", "WxH", "image size in pixels (default 1280x720)"},
         {"frames", "N", "number of frames to render (default 1)"},
         {"camera", "N", "index of the scene camera to use (default: the first)"},
         {"fps", "N", "scene clock steps per second between frames (default 30)"},
         {"set", "KEY=VALUE", "change a setting (repeatable); see 'cliphud info --settings'"},
         {"stats", "FILE.json", "write per-frame passes, times and target memory"},
         {"tracks", "FILE.json", "tracked objects to add to the scene's (README: Tracked objects)"},
         {"feed", "stdin|udp:PORT", "live feed of tracked-object updates as JSON lines"},
         {"markers", "FILE.jsonl",
          "write every tracked object's HUD state per frame (README: HUD overlay)"}},
        1);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    if (!cl.has("out")) {
        throw UsageError("cliphud render: --out DIR is required");
    }
    Size size = parseSize("size", cl.valueOr("size", "1280x720"));
    int frames = parseInt("frames", cl.valueOr("frames", "1"), 1, 1000000);
    int fps = parseInt("fps", cl.valueOr("fps", "30"), 1, 1000);
    Settings settings;
    applySettingOverrides(settings, cl.values("set"));
    std::optional<std::string> statsPath;
    if (cl.has("stats")) {
        statsPath = cl.value("stats");
        settings.set("stats.timing", "true");
    }
    std::optional<std::string> scenePath;
    if (!cl.positionals().empty()) {
        scenePath = cl.positionals()[0];
    }

    Scene scene = loadScene(scenePath);
    TrackingSources tracking(scene, cl); // --tracks, --feed
    Camera camera = defaultCamera(scene);
    int cameraIndex = -1;
    for (std::size_t c = 0; c < scene.cameras.size() && cameraIndex < 0; ++c) {
        if (scene.cameras[c].node >= 0) {
            cameraIndex = int(c);
        }
    }
    if (cl.has("camera")) {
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

    std::filesystem::path out = cl.value("out");
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec || !std::filesystem::is_directory(out)) {
        throw OutputError(out.string() + ": cannot create the output folder" +
                          (ec ? ": " + ec.message() : ""));
    }

    EglContext context(size.width, size.height);
    GpuScene gpu(scene);
    Renderer renderer;
    HudHook hud(HudHook::Mode::Headless);
    std::optional<MarkersFile> markers;
    if (cl.has("markers")) {
        markers.emplace(cl.value("markers"));
    }
    std::optional<StatsFile> stats;
    if (statsPath) {
        stats.emplace(*statsPath, context.description());
    }
    for (int i = 0; i < frames; ++i) {
        RenderTarget target = context.target();
        FrameInput frame;
        frame.scene = &scene;
        frame.gpu = &gpu;
        frame.camera = camera;
        frame.target = target;
        frame.settings = &settings;
        frame.sceneSeconds = double(i) / double(fps);
        animateScene(scene, float(frame.sceneSeconds));
        const std::vector<TrackedObject>& tracked = tracking.update(scene);
        if (cameraIndex >= 0) {
            frame.camera = cameraFromScene(scene, cameraIndex); // follows an animated node
        }
        hud.attach(frame, tracked, settings);
        renderer.render(frame);
        if (markers) {
            markers->write(i, frame.sceneSeconds, tracked,
                           hud.markers(tracked, frame.camera, target, settings));
        }
        if (stats) {
            stats->add(renderer.stats());
        }
        gl::checkErrors("render");
        if (gl::errorCount() > 0) {
            throw std::runtime_error("OpenGL reported errors while rendering frame " +
                                     std::to_string(i));
        }
        Image image = gl::readPixels(target.framebuffer, target.width, target.height);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", i);
        writePng(out / name, image);
    }
    if (stats) {
        stats->write();
    }
    if (markers) {
        markers->finish();
    }
    std::printf("wrote %d frame%s (%dx%d) to %s\nrenderer: %s\n", frames, frames == 1 ? "" : "s",
                size.width, size.height, out.string().c_str(), context.description().c_str());
    return kExitOk;
}

} // namespace cliphud
