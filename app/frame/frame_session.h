#pragma once
// One frame, assembled in one place: the scene, its GPU copy, the renderer, the tracked-object
// sources, the HUD and the scene clock, stepped the same way by the viewer, `cliphud render`,
// `cliphud bench`, the soak test and the GL tests.
//
//   FrameSession session(std::move(scene), HudHook::Mode::Headless, std::move(tracking));
//   each frame:  session.advance(seconds);             // animation, then tracked objects
//                session.draw({camera, target, &settings.options()});
//                session.markers();                    // this frame's HUD layout
//
// Contract: a GL context is current from construction to destruction (the GPU scene lives in
// it). advance() before draw() in a frame; without advance() the scene stays as loaded. Without
// tracking sources the frame has no tracked objects and so no overlay passes.

#include "app/hud/hud_hook.h"
#include "app/tracking/tracking_sources.h"
#include "render/renderer.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace cliphud {

// What one draw needs besides the session's own state.
struct FrameView {
    Camera camera;
    RenderTarget target;
    const Options* options = nullptr;
    Insets hudInsets{}; // added to overlay.safeMargin (the viewer keeps arrows off its panel)
    // Tests: targets to read back after the frame (FrameInput::readback).
    std::map<std::string, std::vector<float>>* readback = nullptr;
};

class FrameSession {
public:
    FrameSession(Scene scene, HudHook::Mode hud, std::unique_ptr<TrackingSources> tracking = {});
    // The GPU scene points into the scene: a session stays where it was made.
    FrameSession(const FrameSession&) = delete;
    FrameSession& operator=(const FrameSession&) = delete;

    // The scene clock moves to `seconds`: the scene's animations (all, or only animation
    // `animation`: options.scene.animation), then the tracked objects. A change of animation
    // puts the nodes back in their loaded pose (TRS and morph weights) first, so the one left
    // off leaves no trace.
    // Timed feed objects are sampled at the feed clock's now minus tracking.delay (the feed
    // clock is the scene clock for a replay in `cliphud render`, else the steady clock).
    void advance(double seconds, int animation = -1,
                 const TrackingOptions& tracking = kTrackingDefaults);
    // Renders the frame into view.target; the HUD is drawn into it when the options call for it.
    // The primitives take the materials of options.scene.variant (KHR_materials_variants).
    void draw(const FrameView& view);

    // A frame that is not drawn (the frames before `cliphud render --range`): leaves behind on the
    // CPU what draw() would, so the frames after it come out the same: the material variant and
    // the HUD's hysteresis (the marker layout runs when draw() would run it, or always with
    // `layout`: markers() is read every frame). markers() then gives this frame's layout.
    void step(const FrameView& view, bool layout);
    // Whether a frame with these options hands its image to the next (ssr.source=previous
    // marches the previous frame): such a frame must be drawn for the next one to come out the
    // same.
    static bool feedsNextFrame(const Options& options);

    // Another scene (the viewer's drag and drop): uploaded, and the tracked objects rebuilt for
    // it. Returns what TrackingSources::sceneChanged says.
    std::string replaceScene(Scene next);
    // A fresh renderer: no history, no pooled targets (a benchmark's next configuration).
    void resetRenderer();
    // The --env image that env.source=file lights with (null: none); kept across scenes.
    void setEnvironmentFile(std::shared_ptr<const FloatImage> image) {
        mEnvironmentFile = std::move(image);
    }
    const Renderer& renderer() const { return *mRenderer; }

    Scene& scene() { return mScene; }
    const Scene& scene() const { return mScene; }
    GpuScene& gpu() { return *mGpu; }
    double sceneSeconds() const { return mSeconds; }
    const std::vector<TrackedObject>& tracked() const;
    const TrackingSources* tracking() const { return mTracking.get(); }
    // This frame's markers, after draw() (placed by the overlay pass, or without its depth test
    // when it did not run).
    const std::vector<PlacedMarker>& markers();
    const FrameStats& stats() const { return mRenderer->stats(); }
    const FramePlan& plan() const { return mRenderer->plan(); }

private:
    Scene mScene;
    std::unique_ptr<GpuScene> mGpu; // points into mScene
    std::unique_ptr<Renderer> mRenderer;
    std::unique_ptr<TrackingSources> mTracking;
    HudHook mHud;
    double mSeconds = 0.0;
    // The animation that played last, and every node's TRS as loaded, to go back to.
    int mAnimation = -1;
    std::vector<Node> mLoadedPose;
    FrameView mLast; // the last draw's view, for markers()
    std::shared_ptr<const FloatImage> mEnvironmentFile;
};

} // namespace cliphud
