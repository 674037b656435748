#pragma once

// Draws a MarkerLayout into an ImGui draw list: a ring (point objects) or corner brackets
// (objects with bounds: the visible part of their box, also when its centre is out of view) on
// screen, a rotated arrow on the safe border off screen, and a label "Car 12  48 m" beside each;
// colours from the object, alpha from the layout (fade, occlusion and stale dims included).
//
// Contract: ImGui core only (no backend, no GLFW, no GL), so the same draw list is rendered by
// the OpenGL3 backend in the viewer and inside the headless EGL context, and can be built and
// inspected on the CPU in tests. Call it between ImGui::NewFrame() and ImGui::Render() on any
// draw list (GetForegroundDrawList(), GetBackgroundDrawList() or a window's); style.font null
// means ImGui::GetFont() of the current context. Markers are drawn best rank last, so on top.
// With 16-bit indices (Debian's ImGui) a list holds 64K vertices unless it has
// ImDrawListFlags_AllowVtxOffset (set by backends with RendererHasVtxOffset, OpenGL3 included);
// without that flag drawing stops before the limit and the returned count says how far it got.
// Labels are kept inside the list's clip rectangle; with declutterLabels a label that would
// overlap the label of a better-ranked marker is left out (the marker itself is drawn).

#include "overlay/marker_layout.h"
#include "overlay/tracked_object.h"

#include <imgui.h>

#include <cstddef>
#include <vector>

namespace cliphud {

constexpr float kLabelPadding = 2.0f; // px around label text, inside its box

struct HudStyle {
    float arrowSize = 16.0f;                  // px, tip to base
    float markerSize = 10.0f;                 // px, ring radius
    float thickness = 2.0f;                   // px, ring and bracket lines
    float textScale = 1.0f;                   // times the font's size
    float opacity = 1.0f;                     // whole HUD
    ImU32 outline = IM_COL32(0, 0, 0, 170);   // dark edge around shapes, for any background
    ImU32 labelBack = IM_COL32(0, 0, 0, 120); // box behind label text
    ImFont* font = nullptr;
    bool declutterLabels = true; // drop a label that would overlap a better-ranked one
};

struct HudDrawCounts {
    std::size_t markers = 0; // on-screen markers drawn
    std::size_t arrows = 0;
    std::size_t labels = 0;
    std::size_t labelsHidden = 0; // dropped by declutterLabels
    bool truncated = false;       // stopped at the 16-bit vertex limit
};

HudDrawCounts drawHud(ImDrawList& list, const std::vector<TrackedObject>& objects,
                      const MarkerLayout& layout, const HudStyle& style);

// "48 m", "4.2 m", "1.3 km" into buf (at least 16 bytes); returns the length.
std::size_t formatDistance(float metres, char* buf);

// Linear [0, 1] to 8-bit sRGB, by table (the HUD is drawn onto the tone-mapped sRGB image).
unsigned char linearToSrgb8(float linear);

} // namespace cliphud
