// `cliphud view [SCENE]`: the viewer window (GLFW + ImGui panel). With --frames N it runs N
// frames and exits, saving the last one with --screenshot, so tests can drive it.

#include "app/cli/command_line.h"
#include "app/cli/environment_choice.h"
#include "app/cli/scene_choice.h"
#include "app/cli/setting_overrides.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "app/gui/path_panel.h"
#include "app/gui/viewer_panel.h"
#include "app/io/path_file.h"
#include "app/io/png_file.h"
#include "app/io/scene_file.h"
#include "app/platform/glfw_window.h"
#include "app/frame/frame_session.h"
#include "app/tracking/feed_latency.h"
#include "app/tracking/tracking_sources.h"
#include "app/viewer/camera_controls.h"
#include "app/viewer/ego_camera.h"
#include "app/viewer/hotkeys.h"
#include "app/viewer/key_event_queue.h"
#include "app/viewer/view_options.h"
#include "render/gl/debug_output.h"
#include "render/gl/readback.h"
#include "render/log.h"
#include "render/orbit_camera.h"
#include "render/printable.h"
#include "render/renderer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace cliphud {
namespace {

// Files dropped on the window since the last frame; GLFW's callback has no user pointer here.
std::vector<std::string> gDropped;

void onDrop(GLFWwindow*, int count, const char** paths) {
    for (int i = 0; i < count; ++i) {
        gDropped.emplace_back(paths[i]);
    }
}

void describe(PanelState& panel, const Scene& scene) {
    panel.sceneName = scene.name;
    panel.nodes = scene.nodes.size();
    panel.meshes = scene.meshes.size();
    panel.triangles = scene.triangleCount();
    panel.cameras = scene.cameras.size();
    panel.sceneCamera = -1;
}

std::filesystem::path nextScreenshotPath() {
    for (int i = 0; i < 10000; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "cliphud_%03d.png", i);
        if (!std::filesystem::exists(name)) {
            return name;
        }
    }
    return "cliphud_screenshot.png";
}

// ImGui's context and backends, torn down in reverse order even when the loop throws.
struct ImGuiSession {
    explicit ImGuiSession(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // never write imgui.ini into the user's folder
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 450 core");
    }
    ~ImGuiSession() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;
};

} // namespace

int runView(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud view", "[SCENE]",
        std::string("Opens the viewer window on SCENE (.gltf/.glb), or on the built-in "
                    "road scene.\n\nhotkeys:\n") +
            hotkeysHelpText(),
        withTrackingOptions(withEnvironmentOption(withSceneChoiceOptions(
            {{"size", "WxH", "initial window size (default 1280x720)"},
             {"frames", "N", "run N frames, then exit (for tests and screenshots)"},
             {"screenshot", "FILE", "with --frames: save the last frame as a PNG"},
             {"set", "KEY=VALUE", "change a setting (repeatable); see 'cliphud info --settings'"},
             {"path", "PATH", "play a camera path: FILE.json, 'default', 'scene' or 'scene:N'"},
             {"camera", "ego",
              "ride the feed's host vehicle (an OSI feed's host_vehicle_id) at the driver's "
              "eye; the orbit until it appears"},
             {"step", "SECONDS",
              "advance the clocks by a fixed step per frame (tests, recordings)"},
             {"shot", "N=FILE", "save frame N (1 = first) as a PNG (repeatable)"}}))),
        1);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    Size size = parseSize("size", cl.valueOr("size", "1280x720"));
    int maxFrames = cl.has("frames") ? parseInt("frames", cl.value("frames"), 1, 100000000) : 0;
    std::optional<std::string> screenshot;
    if (cl.has("screenshot")) {
        if (maxFrames == 0) {
            throw UsageError("cliphud view: --screenshot needs --frames N");
        }
        screenshot = cl.value("screenshot");
    }
    std::optional<std::string> scenePath;
    if (!cl.positionals().empty()) {
        scenePath = cl.positionals()[0];
    }
    Settings settings;
    applySettingOverrides(settings, cl.values("set"));
    applyAnimationOption(cl, settings);
    // Read before the scene, a window or a context: a bad image fails fast with exit code 3.
    const std::shared_ptr<const FloatImage> environment = applyEnvironmentOption(cl, settings);
    std::optional<double> fixedStep;
    if (cl.has("step")) {
        fixedStep = parseSeconds("step", cl.value("step"));
    }
    std::vector<std::pair<int, std::string>> shots = parseShots(cl.values("shot"));
    const bool rideEgo = cl.has("camera");
    if (rideEgo && cl.value("camera") != "ego") {
        throw UsageError("--camera: the viewer takes 'ego' (ride the feed's host vehicle), got '" +
                         printable(cl.value("camera")) + "'; pick scene cameras in the panel");
    }
    if (rideEgo && (!cl.has("feed") || cl.has("path"))) {
        throw UsageError(cl.has("path") ? "cliphud view: give --path or --camera, not both"
                                        : "--camera ego: rides the host vehicle of a --feed; "
                                          "there is no --feed");
    }

    // Load before opening the window, so a bad file fails fast with exit code 3.
    SceneLoadOptions loadOptions = sceneLoadOptions(cl);
    Scene loaded = loadScene(scenePath, loadOptions);
    applyVariantOption(cl, loaded, settings);
    checkSceneChoices(loaded, settings.options());
    auto tracking = std::make_unique<TrackingSources>(loaded, cl); // --tracks, --feed
    CameraControls controls;
    PathPanelState pathPanel;
    if (cl.has("path")) {
        controls.path().set(resolvePath(cl.value("path"), loaded), cl.value("path"), settings);
        std::snprintf(pathPanel.file, sizeof pathPanel.file, "%s", cl.value("path").c_str());
    }

    // GL objects are declared after the window so they are destroyed while its context lives.
    GlfwWindow window("cliphud", size.width, size.height);
    glfwSetDropCallback(window.handle(), onDrop);
    KeyEventQueue keyEvents(window.handle()); // before ImGui, whose key callback calls it
    ImGuiSession imgui(window.handle());
    FrameSession session(std::move(loaded), HudHook::Mode::ViewerFrame, std::move(tracking));
    session.setEnvironmentFile(environment);
    const Scene& scene = session.scene();

    PanelState panel;
    panel.contextDescription = window.description();
    describe(panel, scene);
    // The orbit starts from the scene's camera or, without one, the framed view that `cliphud
    // render` uses (the same view.* settings; changing them in the panel frames it again).
    const float startAspect = float(size.width) / float(size.height);
    Camera start = defaultCamera(scene, startAspect, settings.options().view);
    ViewOptions framedFor = settings.options().view;
    panel.fovDegrees = glm::degrees(start.fovY);
    OrbitCamera orbit(start);
    if (cl.has("path")) {
        controls.setMode(CameraMode::Path, start, settings);
    }
    Camera shown = start; // the camera of the last frame: what record mode adds

    auto last = std::chrono::steady_clock::now();
    FeedLatency latency;
    double sceneClock = 0.0;
    bool paused = false;
    for (int frame = 0; !window.shouldClose(); ++frame) {
        glfwPollEvents();
        // A dropped file opens at its default scene, with its own animations and variants; a
        // scene picked in the panel reloads the same file, keeping them (they are the file's).
        std::vector<std::pair<std::string, int>> opens;
        for (const std::string& path : gDropped) {
            opens.emplace_back(path, -1);
        }
        if (panel.openScene >= 0 && scenePath) {
            opens.emplace_back(*scenePath, panel.openScene);
        }
        panel.openScene = -1;
        for (const auto& [path, sceneIndex] : opens) {
            try {
                SceneLoadOptions options = loadOptions;
                options.scene = sceneIndex;
                session.replaceScene(loadScene(path, options));
                if (sceneIndex < 0) {
                    settings.change([](Options& o) { o.scene = SceneOptions{}; });
                }
                scenePath = path;
                describe(panel, scene);
                start = defaultCamera(scene, startAspect, settings.options().view);
                orbit.reset(start);
                panel.fovDegrees = glm::degrees(start.fovY);
                panel.statusLine = "opened " + path +
                                   (sceneIndex >= 0 ? ", scene " + std::to_string(sceneIndex) : "");
                panel.statusIsError = false;
            } catch (const std::exception& e) {
                panel.statusLine = e.what(); // keep the current scene
                panel.statusIsError = true;
                logError(e.what());
            }
        }
        gDropped.clear();

        RenderTarget target = window.target();
        if (target.width <= 0 || target.height <= 0) {
            // Minimised: nothing to draw; do not spin the CPU.
            glfwWaitEventsTimeout(0.1);
            continue;
        }

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        const ImGuiIO& io = ImGui::GetIO();
        HotkeyContext keys{panel, settings, controls, shown, paused};
        dispatchHotkeys(keyEvents.drain(), io.WantCaptureKeyboard, keys);
        if (keys.quit) {
            window.requestClose();
        }
        double step = fixedStep ? *fixedStep : double(io.DeltaTime);
        controls.handleInput(float(step));
        if (!io.WantCaptureMouse && controls.mode() == CameraMode::Orbit) {
            if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
                orbit.rotate(io.MouseDelta.x, io.MouseDelta.y);
                panel.sceneCamera = -1;
            }
            if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
                orbit.pan(io.MouseDelta.x, io.MouseDelta.y, float(target.height));
                panel.sceneCamera = -1;
            }
            if (io.MouseWheel != 0.0f) {
                orbit.zoom(io.MouseWheel);
                panel.sceneCamera = -1;
            }
        }
        drawViewerPanel(panel, scene, settings, session.stats());
        if (panel.showPanel) {
            drawPathPanel(pathPanel, controls, scene, settings, shown);
        }
        drawHelpOverlay(panel);
        const ViewOptions& wanted = settings.options().view;
        if (wanted.yaw != framedFor.yaw || wanted.pitch != framedFor.pitch ||
            wanted.distance != framedFor.distance) {
            framedFor = wanted;
            if (defaultCameraIndex(scene) < 0) {
                start = defaultCamera(scene, startAspect, wanted);
                panel.resetCamera = true;
            }
        }
        if (panel.resetCamera) {
            orbit.reset(start);
            panel.fovDegrees = glm::degrees(start.fovY);
            panel.sceneCamera = -1;
            panel.resetCamera = false;
        }
        if (panel.vsync != window.vsync()) {
            window.setVsync(panel.vsync);
        }

        sceneClock += paused ? 0.0 : step;
        session.advance(sceneClock, settings.options().scene.animation,
                        settings.options().tracking);
        Camera camera = orbit.camera();
        camera.fovY = glm::radians(panel.fovDegrees);
        if (panel.sceneCamera >= 0) {
            camera = cameraFromScene(scene, panel.sceneCamera);
        }
        if (controls.mode() != CameraMode::Orbit) {
            camera = controls.camera(camera, camera, step, settings);
        }
        if (rideEgo) {
            const TrackingSources* sources = session.tracking();
            if (const TrackedObject* ego = sources ? sources->registry().ego() : nullptr) {
                camera = egoCamera(*ego, camera);
            }
        }
        shown = camera;
        FrameView view{camera, target, &settings.options()};
        // Markers, arrows and labels into ImGui's background; arrows keep clear of a panel
        // docked at the left edge, which would hide them.
        if (panel.panelRight > 0.0f && panel.panelLeft < 0.25f * float(target.width)) {
            view.hudInsets.left = panel.panelRight;
        }
        session.draw(view);
        panel.tracked = &session.tracked();
        panel.markers = &session.markers();
        ImGui::Render();
        glViewport(0, 0, target.width, target.height);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        bool lastFrame = maxFrames > 0 && frame + 1 >= maxFrames;
        for (const auto& [number, file] : shots) {
            if (number == frame + 1) {
                writePng(file, gl::readPixels(0, target.width, target.height));
            }
        }
        if (panel.screenshotRequested || (lastFrame && screenshot)) {
            std::filesystem::path path = (lastFrame && screenshot)
                                             ? std::filesystem::path(*screenshot)
                                             : nextScreenshotPath();
            writePng(path, gl::readPixels(0, target.width, target.height));
            panel.statusLine = "saved " + path.string();
            panel.statusIsError = false;
            panel.screenshotRequested = false;
            if (lastFrame) {
                std::printf("saved %s (%dx%d)\n", path.string().c_str(), target.width,
                            target.height);
            }
        }
        gl::checkErrors("viewer frame");
        window.present();
        if (const TrackingSources* sources = session.tracking()) {
            latency.framePresented(FeedReader::now(), sources->appliedArrivals());
        }

        auto now = std::chrono::steady_clock::now();
        panel.pushFrameTime(std::chrono::duration<float, std::milli>(now - last).count());
        last = now;
        if (lastFrame) {
            break;
        }
    }
    if (latency.count() > 0) {
        logInfo("feed " + session.tracking()->feed()->name() + ": " + latency.summary());
    }
    return gl::errorCount() > 0 && maxFrames > 0 ? kExitRuntime : kExitOk;
}

} // namespace cliphud
