#pragma once
// The overlay options (overlay_options.h, the overlay.* settings) as the layout's options and
// the drawing's style, so the viewer, `cliphud render` and path events all read them one way.
//
// Contract: every overlay option that shapes markers lands here; OverlayOptions::enabled is the
// caller's switch (skip the layout and the drawing). The safe margin applies to all four edges.

#include "app/hud/hud_draw.h"
#include "overlay/marker_layout.h"
#include "overlay/overlay_options.h"

namespace cliphud {

// fontSize: the HUD font's size in pixels (ImGui's default font is 13), for the spacing that
// stacked labels need.
MarkerLayoutOptions markerLayoutOptions(const OverlayOptions& options, float fontSize = 13.0f);
HudStyle hudStyle(const OverlayOptions& options);

} // namespace cliphud
