#include "render/settings.h"

#include "render/printable.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace cliphud {
namespace {

std::vector<SettingSpec> makeTable() {
    using T = SettingType;
    // clang-format off
    return {
        {"render.msaa",
         T::Int,
         1,
         1,
         8,
         {"1", "2", "4", "8"},
         "MSAA samples per pixel (1 = off): smoother edges for 2-8x the forward-pass memory"},
        {"render.msaaDepth", T::Choice, 0, 0, 0, {"closest", "sample0", "average"},
         "MSAA depth resolve for SSR: closest sample (no halos), sample 0, or the average (wrong: "
         "a depth where no surface is; kept to show the halos it makes)"},
        {"render.exposure",
         T::Float,
         1.0,
         0.01,
         64.0,
         {},
         "exposure multiplier before tone mapping"},
        {"render.culling",
         T::Bool,
         1,
         0,
         1,
         {},
         "skip nodes outside the view frustum (off: draw everything, for comparison)"},
        {"ssr.enabled",
         T::Bool,
         1,
         0,
         1,
         {},
         "screen-space reflections on reflective materials (wet roads); off saves the pass"},
        {"ssr.roughnessCutoff",
         T::Float,
         0.3,
         0.0,
         1.0,
         {},
         "materials rougher than this get no reflection: lower is cheaper, fewer surfaces"},
        {"ssr.maxSteps",
         T::Int,
         64,
         1,
         512,
         {},
         "march steps per ray: more reach and fewer misses, linear cost per pixel"},
        {"ssr.stepSize",
         T::Float,
         0.5,
         0.01,
         10.0,
         {},
         "view-space metres per step: longer reaches further but skips thin objects"},
        // Default from `cliphud bench ssr` (README): Hi-Z at 64 steps reflects the most of what
        // is on screen (coverage, PSNR) with a third of the linear march's depth fetches.
        {"ssr.method", T::Choice, 3, 0, 0, {"linear", "refine", "dda", "hiz", "planar"},
         "linear: the seed's march; refine: + binary search; dda: per-pixel screen DDA; hiz: "
         "depth-pyramid traversal; planar: exact mirror render (a second scene pass)"},
        {"ssr.stage", T::Choice, 0, 0, 0, {"compute", "fragment"},
         "run the march as a compute or a fragment shader (same code; kept to measure both)"},
        {"ssr.stride", T::Float, 2.0, 1.0, 32.0, {},
         "dda: pixels per step; larger reaches further for the same steps, misses thin objects"},
        {"ssr.jitter", T::Float, 1.0, 0.0, 1.0, {},
         "per-pixel random start offset: trades banding for noise"},
        // Half by default (`cliphud bench ssr`): with ssr-resolve it is as accurate on what is on
        // screen as full resolution (within a dB either way) for about 40% of the depth reads.
        {"ssr.resolution", T::Choice, 1, 0, 0, {"full", "half"},
         "trace one ray per 2x2 pixels (half) and give each pixel its own hit from its "
         "neighbours', or one ray per pixel (full): half is cheaper, misses more thin things"},
        {"ssr.source", T::Choice, 0, 0, 0, {"current", "previous"},
         "current: this frame's colour and depth; previous: last frame's copies, as the seed did"},
        {"ssr.reprojection", T::Bool, 1, 0, 1, {},
         "with source=previous: reproject rays into last frame's view (off: the seed's error)"},
        {"ssr.debug", T::Choice, 0, 0, 0,
         {"none", "reflection", "confidence", "steps", "difference"},
         "show the reflection only, the hit mask, steps per pixel, or |result - planar reference|"},
        {"ssr.thickness",
         T::Float,
         0.6,
         0.01,
         10.0,
         {},
         "how far behind the depth buffer a ray may pass and still hit: more hits, more halos"},
        // 1000 m, the road scene's far plane: at 120 m rays missed the buildings further down the
        // road that are on screen (`cliphud bench ssr`); Hi-Z and the DDA pay per screen cell,
        // not per metre, and the linear march stops at its steps long before.
        {"ssr.maxDistance",
         T::Float,
         1000.0,
         1.0,
         10000.0,
         {},
         "longest reflected ray in metres: shorter is cheaper and fades distant reflections"},
        {"ssr.edgeFade",
         T::Float,
         0.12,
         0.0,
         0.5,
         {},
         "fade hits whose ray runs off the screen within this fraction of it, measured along "
         "the ray (hides the cut-off; rays leaving through another border keep full strength)"},
        {"ssr.facingFade",
         T::Float,
         0.3,
         0.0,
         1.0,
         {},
         "fade for rays turning back toward the camera, which the screen cannot contain"},
        {"ssr.intensity", T::Float, 1.0, 0.0, 4.0, {}, "strength of the reflection"},
        {"overlay.enabled", T::Bool, 1, 0, 1, {}, "draw the HUD markers for tracked objects"},
        {"overlay.arrows", T::Bool, 1, 0, 1, {},
         "arrows on the safe-area border for objects off screen or behind (off: hide them)"},
        {"overlay.labels", T::Bool, 1, 0, 1, {}, "label every marker with its name and distance"},
        {"overlay.declutter", T::Bool, 1, 0, 1, {},
         "leave out a label that would overlap a better-ranked marker's label"},
        {"overlay.stacking", T::Bool, 1, 0, 1, {},
         "spread arrows that would overlap along the border (off: they may pile up)"},
        {"overlay.occlusion", T::Choice, 1, 0, 0, {"hide", "dim", "show"},
         "on-screen markers behind scene geometry (depth test): hide, dim or show them"},
        {"overlay.occludedAlpha", T::Float, 0.35, 0.0, 1.0, {},
         "opacity of occluded markers with occlusion=dim"},
        {"overlay.safeMargin", T::Float, 24.0, 0.0, 1000.0, {},
         "pixels kept free at every viewport edge; markers there turn into arrows on it"},
        {"overlay.maxMarkers", T::Int, 256, 0, 1000000, {},
         "most markers shown; the lowest ranked (priority, then distance) are dropped"},
        {"overlay.fadeStart", T::Float, 150.0, 0.0, 1e6, {},
         "metres: markers start fading beyond this distance"},
        {"overlay.fadeEnd", T::Float, 600.0, 0.0, 1e6, {},
         "metres: markers are at overlay.fadeMinAlpha from this distance on"},
        {"overlay.fadeMinAlpha", T::Float, 0.25, 0.0, 1.0, {},
         "opacity of distant markers (0 hides everything beyond overlay.fadeEnd)"},
        {"overlay.arrowSize", T::Float, 16.0, 4.0, 128.0, {},
         "pixels: edge arrow length, also the least spacing between stacked arrows"},
        {"overlay.markerSize", T::Float, 10.0, 2.0, 128.0, {},
         "pixels: radius of the ring around a point marker"},
        {"overlay.textScale", T::Float, 1.0, 0.5, 4.0, {}, "label text size, times the font's"},
        {"overlay.opacity", T::Float, 1.0, 0.0, 1.0, {}, "opacity of the whole HUD"},
        {"stats.timing",
         T::Bool,
         0,
         0,
         1,
         {},
         "time every pass (GPU timer queries, or glFinish + CPU clock on llvmpipe); costs a stall"},
    };
    // clang-format on
}

bool parseBool(const std::string& v, bool& out) {
    if (v == "true" || v == "1" || v == "on" || v == "yes") {
        out = true;
        return true;
    }
    if (v == "false" || v == "0" || v == "off" || v == "no") {
        out = false;
        return true;
    }
    return false;
}

bool parseNumber(const std::string& v, double& out) {
    if (v.empty() || std::isspace(static_cast<unsigned char>(v[0]))) {
        return false;
    }
    errno = 0;
    char* end = nullptr;
    out = std::strtod(v.c_str(), &end);
    return end != nullptr && *end == '\0' && errno == 0 && std::isfinite(out);
}

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

const std::vector<SettingSpec>& settingSpecs() {
    static const std::vector<SettingSpec> table = makeTable();
    return table;
}

const SettingSpec* findSetting(const std::string& key) {
    for (const SettingSpec& s : settingSpecs()) {
        if (s.key == key) {
            return &s;
        }
    }
    return nullptr;
}

Settings::Settings() {
    for (const SettingSpec& s : settingSpecs()) {
        mValues.push_back(s.defaultValue);
    }
}

std::size_t Settings::index(const std::string& key, SettingType expected) const {
    const auto& table = settingSpecs();
    for (std::size_t i = 0; i < table.size(); ++i) {
        if (table[i].key == key) {
            if (table[i].type != expected) {
                throw SettingError(key + ": read with the wrong type");
            }
            return i;
        }
    }
    throw SettingError("unknown setting '" + printable(key) + "'");
}

bool Settings::getBool(const std::string& key) const {
    return mValues[index(key, SettingType::Bool)] != 0.0;
}
int Settings::getInt(const std::string& key) const {
    return int(mValues[index(key, SettingType::Int)]);
}
float Settings::getFloat(const std::string& key) const {
    return float(mValues[index(key, SettingType::Float)]);
}
const std::string& Settings::getChoice(const std::string& key) const {
    std::size_t i = index(key, SettingType::Choice);
    return settingSpecs()[i].choices[std::size_t(mValues[i])];
}

double Settings::number(const std::string& key) const {
    const SettingSpec* spec = findSetting(key);
    if (spec == nullptr) {
        throw SettingError("unknown setting '" + printable(key) + "'");
    }
    return mValues[std::size_t(spec - settingSpecs().data())];
}

void Settings::setNumber(const std::string& key, double value) {
    const SettingSpec* spec = findSetting(key);
    if (spec == nullptr) {
        throw SettingError("unknown setting '" + printable(key) + "'");
    }
    std::size_t i = std::size_t(spec - settingSpecs().data());
    if (spec->type == SettingType::Int || spec->type == SettingType::Float) {
        value = std::clamp(value, spec->minimum, spec->maximum);
    }
    if (mValues[i] != value) {
        mValues[i] = value;
        ++mVersion;
    }
}

void Settings::set(const std::string& key, const std::string& value) {
    const SettingSpec* spec = findSetting(key);
    if (spec == nullptr) {
        std::string known;
        for (const SettingSpec& s : settingSpecs()) {
            known += (known.empty() ? "" : ", ") + s.key;
        }
        throw SettingError("unknown setting '" + printable(key) + "' (known: " + known + ")");
    }
    std::size_t i = std::size_t(spec - settingSpecs().data());
    double parsed = 0.0;
    switch (spec->type) {
    case SettingType::Bool: {
        bool b = false;
        if (!parseBool(value, b)) {
            throw SettingError(key + ": expected true or false, got '" + printable(value) + "'");
        }
        parsed = b ? 1.0 : 0.0;
        break;
    }
    case SettingType::Int: {
        bool ok = parseNumber(value, parsed) && parsed == std::floor(parsed) &&
                  parsed >= spec->minimum && parsed <= spec->maximum;
        if (ok && !spec->choices.empty()) {
            ok = std::find(spec->choices.begin(), spec->choices.end(), formatNumber(parsed)) !=
                 spec->choices.end();
        }
        if (!ok) {
            std::string accepted = spec->choices.empty()
                                       ? "a whole number from " + formatNumber(spec->minimum) +
                                             " to " + formatNumber(spec->maximum)
                                       : "one of";
            for (const std::string& c : spec->choices) {
                accepted += " " + c;
            }
            throw SettingError(key + ": expected " + accepted + ", got '" + printable(value) + "'");
        }
        break;
    }
    case SettingType::Float:
        if (!parseNumber(value, parsed) || parsed < spec->minimum || parsed > spec->maximum) {
            throw SettingError(key + ": expected a number from " + formatNumber(spec->minimum) +
                               " to " + formatNumber(spec->maximum) + ", got '" + printable(value) +
                               "'");
        }
        break;
    case SettingType::Choice: {
        auto it = std::find(spec->choices.begin(), spec->choices.end(), value);
        if (it == spec->choices.end()) {
            std::string accepted;
            for (const std::string& c : spec->choices) {
                accepted += (accepted.empty() ? "" : ", ") + c;
            }
            throw SettingError(key + ": expected one of " + accepted + ", got '" +
                               printable(value) + "'");
        }
        parsed = double(it - spec->choices.begin());
        break;
    }
    }
    if (mValues[i] != parsed) {
        mValues[i] = parsed;
        ++mVersion;
    }
}

void Settings::assign(const std::string& keyEqualsValue) {
    auto eq = keyEqualsValue.find('=');
    if (eq == std::string::npos || eq == 0) {
        throw SettingError("expected KEY=VALUE, got '" + printable(keyEqualsValue) + "'");
    }
    set(keyEqualsValue.substr(0, eq), keyEqualsValue.substr(eq + 1));
}

std::string Settings::text(const std::string& key) const {
    const SettingSpec* spec = findSetting(key);
    if (spec == nullptr) {
        throw SettingError("unknown setting '" + printable(key) + "'");
    }
    double v = mValues[std::size_t(spec - settingSpecs().data())];
    switch (spec->type) {
    case SettingType::Bool:
        return v != 0.0 ? "true" : "false";
    case SettingType::Choice:
        return spec->choices[std::size_t(v)];
    default:
        return formatNumber(v);
    }
}

} // namespace cliphud
