#pragma once
// What the user chose for the HUD: the overlay.* rows of the settings table bind to these
// members, and the defaults here are the settings' defaults. Plain data, no GL.

#include <cstdint>

namespace cliphud {

enum class OcclusionMode : std::uint8_t { Hide, Dim, Show };

struct OverlayOptions {
    bool enabled = true;   // markers for tracked objects at all
    bool arrows = true;    // edge arrows for objects off screen or behind
    bool labels = true;    // name and distance beside every marker
    bool declutter = true; // leave out a label that would overlap a better-ranked one
    bool stacking = true;  // spread overlapping arrows along the border
    OcclusionMode occlusion = OcclusionMode::Dim;
    float occludedAlpha = 0.35f; // opacity of occluded markers with occlusion Dim
    float staleAlpha = 0.4f;     // opacity of stale objects (not updated for tracking.staleAfter)
    float safeMargin = 24.0f;    // px kept free at every viewport edge
    int maxMarkers = 256;        // most markers shown, the best ranked
    float fadeStart = 150.0f;    // m: full opacity up to here
    float fadeEnd = 600.0f;      // m: fadeMinAlpha from here on
    float fadeMinAlpha = 0.25f;  // 0 hides everything beyond fadeEnd
    float arrowSize = 16.0f;     // px: arrow length, least spacing of stacked arrows
    float markerSize = 10.0f;    // px: ring radius of a point marker
    float textScale = 1.0f;      // label text, times the font's size
    float opacity = 1.0f;        // the whole HUD
};

inline constexpr OverlayOptions kOverlayDefaults{};

} // namespace cliphud
