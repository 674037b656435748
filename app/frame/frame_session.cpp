#include "app/frame/frame_session.h"

#include "render/scene/animation.h"

namespace cliphud {

FrameSession::FrameSession(Scene scene, HudHook::Mode hud,
                           std::unique_ptr<TrackingSources> tracking)
    : mScene(std::move(scene)), mGpu(std::make_unique<GpuScene>(mScene)),
      mRenderer(std::make_unique<Renderer>()), mTracking(std::move(tracking)), mHud(hud),
      mLoadedPose(mScene.nodes) {}

void FrameSession::advance(double seconds, int animation, const TrackingOptions& tracking) {
    mSeconds = seconds;
    if (animation != mAnimation && mLoadedPose.size() == mScene.nodes.size()) {
        for (std::size_t n = 0; n < mScene.nodes.size(); ++n) {
            mScene.nodes[n].translation = mLoadedPose[n].translation;
            mScene.nodes[n].rotation = mLoadedPose[n].rotation;
            mScene.nodes[n].scale = mLoadedPose[n].scale;
            mScene.nodes[n].weights = mLoadedPose[n].weights;
        }
    }
    mAnimation = animation;
    animateScene(mScene, float(seconds), true, animation);
    if (mTracking) {
        mTracking->update(mScene, seconds, tracking);
    }
}

const std::vector<TrackedObject>& FrameSession::tracked() const {
    static const std::vector<TrackedObject> kNone;
    return mTracking ? mTracking->objects() : kNone;
}

void FrameSession::draw(const FrameView& view) {
    if (view.options->scene.variant != mScene.variant) {
        mScene.selectVariant(view.options->scene.variant);
        mGpu->updateMaterials();
    }
    FrameInput input;
    input.scene = &mScene;
    input.gpu = mGpu.get();
    input.camera = view.camera;
    input.target = view.target;
    input.options = view.options;
    input.sceneSeconds = mSeconds;
    input.readback = view.readback;
    input.environmentFile = mEnvironmentFile;
    mHud.attach(input, tracked(), view.options->overlay, view.hudInsets);
    mRenderer->render(input);
    mLast = view;
}

void FrameSession::step(const FrameView& view, bool layout) {
    if (view.options->scene.variant != mScene.variant) {
        mScene.selectVariant(view.options->scene.variant);
        mGpu->updateMaterials();
    }
    mLast = view;
    mHud.skip();
    if (layout || (view.options->overlay.enabled && !tracked().empty())) {
        markers();
    }
}

bool FrameSession::feedsNextFrame(const Options& options) {
    return options.ssr.source == SsrSource::Previous;
}

const std::vector<PlacedMarker>& FrameSession::markers() {
    static const std::vector<PlacedMarker> kNone;
    if (mLast.options == nullptr) {
        return kNone; // nothing drawn yet
    }
    return mHud.markers(tracked(), mLast.camera, mLast.target, mLast.options->overlay);
}

std::string FrameSession::replaceScene(Scene next) {
    mGpu.reset(); // it points into the old scene
    mScene = std::move(next);
    mGpu = std::make_unique<GpuScene>(mScene);
    mLoadedPose = mScene.nodes;
    mAnimation = -1;
    return mTracking ? mTracking->sceneChanged(mScene) : std::string();
}

void FrameSession::resetRenderer() {
    mRenderer = std::make_unique<Renderer>();
}

} // namespace cliphud
