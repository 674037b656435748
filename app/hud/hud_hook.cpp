#include "app/hud/hud_hook.h"

#include "app/hud/hud_settings.h"

namespace cliphud {

HudHook::HudHook(Mode mode) : mMode(mode) {}

void HudHook::attach(FrameInput& frame, const std::vector<TrackedObject>& objects,
                     const OverlayOptions& overlay, const Insets& extraInsets) {
    mPlaced = false;
    frame.trackedObjects = 0;
    frame.overlay = nullptr;
    frame.occlusionProbes = nullptr;
    frame.occlusionResults = nullptr;
    if (!overlay.enabled || objects.empty()) {
        return;
    }
    const RenderTarget target = frame.target;
    const std::vector<OcclusionProbe>& probes =
        mHud.begin(objects, hudCamera(frame.camera, target.width, target.height));
    mResults.clear();
    frame.trackedObjects = objects.size();
    frame.occlusionProbes = &probes;
    frame.occlusionResults = &mResults;
    MarkerLayoutOptions options = markerLayoutOptions(overlay);
    options.safeArea.left += extraInsets.left;
    options.safeArea.top += extraInsets.top;
    options.safeArea.right += extraInsets.right;
    options.safeArea.bottom += extraInsets.bottom;
    const HudStyle style = hudStyle(overlay);
    if (mMode == Mode::Headless && !mImGui) {
        mImGui = std::make_unique<HeadlessImGui>();
    }
    frame.overlay = [this, options, style](const RenderTarget& out) {
        mHud.place(options, mResults);
        mPlaced = true;
        if (mMode == Mode::Headless) {
            ImDrawList& list = mImGui->begin(out.width, out.height);
            mHud.draw(list, style);
            mImGui->end(out.framebuffer, out.width, out.height);
        } else {
            mHud.draw(*ImGui::GetBackgroundDrawList(), style);
        }
    };
}

const std::vector<PlacedMarker>& HudHook::markers(const std::vector<TrackedObject>& objects,
                                                  const Camera& camera, const RenderTarget& target,
                                                  const OverlayOptions& overlay) {
    if (!mPlaced) {
        mHud.begin(objects, hudCamera(camera, target.width, target.height));
        mHud.place(markerLayoutOptions(overlay), {});
        mPlaced = true;
    }
    return mHud.layout().markers();
}

} // namespace cliphud
