#pragma once
// Wires the HUD into a frame for `cliphud render` and the viewer: before renderer.render(frame)
// it projects the tracked objects, hands the renderer their occlusion probes and the overlay
// callback, and inside the overlay pass it places the markers with this frame's depth test and
// draws them through ImGui draw lists: headless into the output framebuffer with its own ImGui
// context (Mode::Headless), or into the background list of the ImGui frame in progress (Mode::
// ViewerFrame; the viewer's ImGui::Render draws it under the panel).
//
// With overlay.enabled off or no objects the frame gets no overlay passes at all; markers() still
// gives the layout (without occlusion) for `--markers` and the panel. The layout runs once a
// frame either way.

#include "app/hud/hud_frame.h"
#include "app/platform/headless_imgui.h"
#include "render/renderer.h"

#include <memory>
#include <vector>

namespace cliphud {

class HudHook {
public:
    enum class Mode { Headless, ViewerFrame };
    explicit HudHook(Mode mode);

    // Call before renderer.render(frame); frame.camera and frame.target must be set. objects
    // must stay alive until after the render.
    // extraInsets: added to overlay.safeMargin (the viewer keeps arrows clear of its panel).
    void attach(FrameInput& frame, const std::vector<TrackedObject>& objects,
                const OverlayOptions& options, const Insets& extraInsets = {});
    // A frame that is not drawn: the next markers() places this frame's markers.
    void skip() { mPlaced = false; }
    // After the render: this frame's markers (placed by the overlay pass, or here when it did
    // not run).
    const std::vector<PlacedMarker>& markers(const std::vector<TrackedObject>& objects,
                                             const Camera& camera, const RenderTarget& target,
                                             const OverlayOptions& options);

    const HudFrame& hud() const { return mHud; }

private:
    Mode mMode;
    std::unique_ptr<HeadlessImGui> mImGui;
    HudFrame mHud;
    std::vector<std::uint8_t> mResults;
    bool mPlaced = false;
};

} // namespace cliphud
