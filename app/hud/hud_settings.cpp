#include "app/hud/hud_settings.h"

namespace cliphud {

MarkerLayoutOptions markerLayoutOptions(const Settings& s, float fontSize) {
    MarkerLayoutOptions o;
    o.arrows = s.getBool("overlay.arrows");
    o.labels = s.getBool("overlay.labels");
    o.stacking = s.getBool("overlay.stacking");
    const std::string& occlusion = s.getChoice("overlay.occlusion");
    o.occlusion = occlusion == "hide"   ? OcclusionMode::Hide
                  : occlusion == "show" ? OcclusionMode::Show
                                        : OcclusionMode::Dim;
    o.occludedAlpha = s.getFloat("overlay.occludedAlpha");
    const float margin = s.getFloat("overlay.safeMargin");
    o.safeArea = {margin, margin, margin, margin};
    o.maxMarkers = s.getInt("overlay.maxMarkers");
    o.fadeStart = s.getFloat("overlay.fadeStart");
    o.fadeEnd = s.getFloat("overlay.fadeEnd");
    o.fadeMinAlpha = s.getFloat("overlay.fadeMinAlpha");
    o.arrowSize = s.getFloat("overlay.arrowSize");
    o.markerSize = s.getFloat("overlay.markerSize");
    o.labelHeight = fontSize * s.getFloat("overlay.textScale") + 2.0f * kLabelPadding + 1.0f;
    return o;
}

HudStyle hudStyle(const Settings& s) {
    HudStyle style;
    style.arrowSize = s.getFloat("overlay.arrowSize");
    style.markerSize = s.getFloat("overlay.markerSize");
    style.textScale = s.getFloat("overlay.textScale");
    style.opacity = s.getFloat("overlay.opacity");
    style.declutterLabels = s.getBool("overlay.declutter");
    return style;
}

} // namespace cliphud
