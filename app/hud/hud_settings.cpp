#include "app/hud/hud_settings.h"

namespace cliphud {

MarkerLayoutOptions markerLayoutOptions(const OverlayOptions& v, float fontSize) {
    MarkerLayoutOptions o;
    o.arrows = v.arrows;
    o.labels = v.labels;
    o.stacking = v.stacking;
    o.occlusion = v.occlusion;
    o.occludedAlpha = v.occludedAlpha;
    o.staleAlpha = v.staleAlpha;
    o.safeArea = {v.safeMargin, v.safeMargin, v.safeMargin, v.safeMargin};
    o.maxMarkers = v.maxMarkers;
    o.fadeStart = v.fadeStart;
    o.fadeEnd = v.fadeEnd;
    o.fadeMinAlpha = v.fadeMinAlpha;
    o.arrowSize = v.arrowSize;
    o.markerSize = v.markerSize;
    o.labelHeight = fontSize * v.textScale + 2.0f * kLabelPadding + 1.0f;
    return o;
}

HudStyle hudStyle(const OverlayOptions& v) {
    HudStyle style;
    style.arrowSize = v.arrowSize;
    style.markerSize = v.markerSize;
    style.textScale = v.textScale;
    style.opacity = v.opacity;
    style.declutterLabels = v.declutter;
    return style;
}

} // namespace cliphud
