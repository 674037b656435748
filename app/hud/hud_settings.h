#pragma once

// The overlay.* rows of the settings table (render/settings.cpp) as the layout's options and the
// drawing's style, so the viewer, `cliphud render` and path events all read them one way.
//
// Contract: every overlay.* setting that shapes markers lands here; overlay.enabled is the
// caller's switch (skip the layout and the drawing). The safe margin applies to all four edges.

#include "app/hud/hud_draw.h"
#include "overlay/marker_layout.h"
#include "render/settings.h"

namespace cliphud {

// fontSize: the HUD font's size in pixels (ImGui's default font is 13), for the spacing that
// stacked labels need.
MarkerLayoutOptions markerLayoutOptions(const Settings& settings, float fontSize = 13.0f);
HudStyle hudStyle(const Settings& settings);

} // namespace cliphud
