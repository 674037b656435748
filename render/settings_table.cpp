// The settings table: one row per setting, binding its dotted key to a member of Options. The
// defaults are the members' initial values (options.h); a row adds the range, the words of a
// choice and the help line.

#include "render/settings.h"

#include <initializer_list>
#include <utility>

namespace cliphud {
namespace {

// The words of each choice, with the enumerator each stands for: the rows and settingWord()
// both read them.
template <class E> using Words = std::initializer_list<std::pair<const char*, E>>;
constexpr Words<Shading> kShadingWords = {{"forward", Shading::Forward},
                                          {"deferred", Shading::Deferred}};
constexpr Words<MsaaDepth> kMsaaDepthWords = {{"closest", MsaaDepth::Closest},
                                              {"sample0", MsaaDepth::FirstSample},
                                              {"average", MsaaDepth::Average}};
constexpr Words<SsrMethod> kMethodWords = {{"linear", SsrMethod::Linear},
                                           {"refine", SsrMethod::Refine},
                                           {"dda", SsrMethod::Dda},
                                           {"hiz", SsrMethod::HiZ},
                                           {"planar", SsrMethod::Planar}};
constexpr Words<SsrStage> kStageWords = {{"compute", SsrStage::Compute},
                                         {"fragment", SsrStage::Fragment}};
constexpr Words<SsrResolution> kResolutionWords = {{"full", SsrResolution::Full},
                                                   {"half", SsrResolution::Half}};
constexpr Words<SsrSource> kSourceWords = {{"current", SsrSource::Current},
                                           {"previous", SsrSource::Previous}};
constexpr Words<SsrDebug> kDebugWords = {{"none", SsrDebug::None},
                                         {"reflection", SsrDebug::Reflection},
                                         {"confidence", SsrDebug::Confidence},
                                         {"steps", SsrDebug::Steps},
                                         {"difference", SsrDebug::Difference}};
constexpr Words<EnvironmentSource> kEnvSourceWords = {{"sky", EnvironmentSource::Sky},
                                                      {"file", EnvironmentSource::File},
                                                      {"none", EnvironmentSource::None}};
constexpr Words<IrradianceMethod> kIrradianceWords = {{"sh", IrradianceMethod::Sh},
                                                      {"map", IrradianceMethod::Map}};
constexpr Words<BloomMode> kBloomWords = {
    {"auto", BloomMode::Auto}, {"on", BloomMode::On}, {"off", BloomMode::Off}};
constexpr Words<ShadowLights> kShadowLightsWords = {
    {"auto", ShadowLights::Auto}, {"all", ShadowLights::All}, {"none", ShadowLights::None}};
constexpr Words<OcclusionMode> kOcclusionWords = {
    {"hide", OcclusionMode::Hide}, {"dim", OcclusionMode::Dim}, {"show", OcclusionMode::Show}};

template <class E> const char* wordIn(Words<E> words, E value) {
    for (const auto& [word, v] : words) {
        if (v == value) {
            return word;
        }
    }
    return "?";
}

template <class T> constexpr SettingType typeOf() {
    if constexpr (std::is_same_v<T, bool>) {
        return SettingType::Bool;
    } else if constexpr (std::is_same_v<T, int>) {
        return SettingType::Int;
    } else {
        static_assert(std::is_same_v<T, float>, "a setting is bool, int, float or an enum");
        return SettingType::Float;
    }
}

// A bool, int or float member of one group.
template <class Group, class T>
SettingSpec row(std::string key, Group Options::*group, T Group::*member, double minimum,
                double maximum, std::string help, std::vector<std::string> allowed = {}) {
    SettingSpec s;
    s.key = std::move(key);
    s.type = typeOf<T>();
    s.minimum = minimum;
    s.maximum = maximum;
    s.choices = std::move(allowed);
    s.help = std::move(help);
    s.read = [group, member](const Options& o) { return double((o.*group).*member); };
    s.write = [group, member](Options& o, double v) {
        if constexpr (std::is_same_v<T, bool>) {
            (o.*group).*member = v != 0.0;
        } else {
            (o.*group).*member = T(v);
        }
    };
    return s;
}

template <class Group>
SettingSpec toggle(std::string key, bool Group::*member, Group Options::*g, std::string help) {
    return row(std::move(key), g, member, 0.0, 1.0, std::move(help));
}

// An enum member: its words, each paired with the enumerator it stands for.
template <class Group, class E>
SettingSpec choice(std::string key, Group Options::*group, E Group::*member, Words<E> words,
                   std::string help) {
    std::vector<std::string> names;
    std::vector<E> values;
    for (const auto& [word, value] : words) {
        names.emplace_back(word);
        values.push_back(value);
    }
    SettingSpec s;
    s.key = std::move(key);
    s.type = SettingType::Choice;
    s.choices = std::move(names);
    s.help = std::move(help);
    s.read = [group, member, values](const Options& o) {
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (values[i] == (o.*group).*member) {
                return double(i);
            }
        }
        return 0.0;
    };
    s.write = [group, member, values](Options& o, double index) {
        (o.*group).*member = values[std::size_t(index)];
    };
    return s;
}

SettingSpec comparison(SettingSpec s) {
    s.comparisonOnly = true;
    return s;
}

std::vector<SettingSpec> makeTable() {
    using O = Options;
    using R = RenderOptions;
    using S = SsrOptions;
    using V = OverlayOptions;
    using W = ViewOptions;
    using E = EnvironmentOptions;
    using L = LightingOptions;
    using H = ShadowOptions;
    std::vector<SettingSpec> t = {
        row("render.msaa", &O::render, &R::msaa, 1, 8,
            "MSAA samples per pixel (1 = off): smoother edges for 2-8x the forward-pass memory",
            {"1", "2", "4", "8"}),
        comparison(choice("render.msaaDepth", &O::render, &R::msaaDepth, kMsaaDepthWords,
                          "MSAA depth resolve for SSR: closest sample (no halos), sample 0, or "
                          "the average (wrong: a depth where no surface is; it shows the halos "
                          "that makes)")),
        choice("render.shading", &O::render, &R::shading, kShadingWords,
               "where the lights are shaded: forward (each drawn fragment) or deferred (a "
               "compute pass over the opaque pixels' surface data; single-sample frames, "
               "layered, glass and blended materials stay forward)"),
        row("render.exposure", &O::render, &R::exposure, 0.01, 64.0,
            "exposure multiplier before tone mapping"),
        row("render.pointSize", &O::render, &R::pointSize, 1.0, 32.0,
            "glTF points: pixels at 720 image rows, scaled with the height (at least 1), so "
            "points read the same at any image size"),
        comparison(toggle("render.culling", &R::culling, &O::render,
                          "skip nodes outside the view frustum (off: draw everything, to measure "
                          "what culling saves)")),
        comparison(toggle("render.lod", &R::lod, &O::render,
                          "draw each MSFT_lod object at the level of detail its screen coverage "
                          "calls for (off: always the finest level, to measure what the coarser "
                          "ones save and cost)")),
        row("render.lodScale", &O::render, &R::lodScale, 0.01, 100.0,
            "MSFT_lod objects count as this many times the screen they cover: above 1 keeps "
            "finer levels further away"),
        // view.*: the framed view of a file without a camera (render/view_framing.h).
        row("view.yaw", &O::view, &W::yaw, -360.0, 360.0,
            "degrees the framed view turns round the model, counter-clockwise seen from above "
            "(180: the back); only for a file without a camera of its own, or render --camera "
            "frame"),
        row("view.pitch", &O::view, &W::pitch, -90.0, 90.0,
            "degrees the framed view rises above its three-quarter elevation of 25 (-25: level; "
            "kept within 89 of the poles); as view.yaw, only the framed view"),
        row("view.distance", &O::view, &W::distance, 0.05, 100.0,
            "the framed view's distance, times the one at which the whole model just fits; as "
            "view.yaw, only the framed view"),
        toggle("ssr.enabled", &S::enabled, &O::ssr,
               "screen-space reflections on reflective materials (wet roads); off saves the pass"),
        row("ssr.roughnessCutoff", &O::ssr, &S::roughnessCutoff, 0.0, 1.0,
            "materials rougher than this get no reflection: lower is cheaper, fewer surfaces"),
        row("ssr.maxSteps", &O::ssr, &S::maxSteps, 1, 512,
            "march steps per ray: more reach and fewer misses, linear cost per pixel"),
        row("ssr.stepSize", &O::ssr, &S::stepSize, 0.01, 10.0,
            "view-space metres per step: longer reaches further but skips thin objects"),
        choice("ssr.method", &O::ssr, &S::method, kMethodWords,
               "linear: the fixed-step march; refine: + binary search; dda: per-pixel screen "
               "DDA; hiz: depth-pyramid traversal; planar: exact mirror render (a second scene "
               "pass)"),
        comparison(choice("ssr.stage", &O::ssr, &S::stage, kStageWords,
                          "run the march as a compute or a fragment shader (same code; the "
                          "fragment stage is there to measure what it costs)")),
        row("ssr.stride", &O::ssr, &S::stride, 1.0, 32.0,
            "dda: pixels per step; larger reaches further for the same steps, misses thin objects"),
        row("ssr.jitter", &O::ssr, &S::jitter, 0.0, 1.0,
            "per-pixel random start offset: trades banding for noise"),
        choice("ssr.resolution", &O::ssr, &S::resolution, kResolutionWords,
               "trace one ray per 2x2 pixels (half) and give each pixel its own hit from its "
               "neighbours', or one ray per pixel (full): half is cheaper, misses more thin "
               "things"),
        comparison(choice("ssr.source", &O::ssr, &S::source, kSourceWords,
                          "current: this frame's colour and depth; previous: last frame's "
                          "copies (the previous-frame source, a frame late, at the cost of two "
                          "copies)")),
        comparison(toggle("ssr.reprojection", &S::reprojection, &O::ssr,
                          "with source=previous: reproject rays into last frame's view (off: "
                          "reflections lag the camera by a frame)")),
        choice("ssr.debug", &O::ssr, &S::debug, kDebugWords,
               "show the reflection only, the hit mask, steps per pixel, or |result - planar "
               "reference|"),
        row("ssr.thickness", &O::ssr, &S::thickness, 0.01, 10.0,
            "how far behind the depth buffer a ray may pass and still hit: more hits, more halos"),
        row("ssr.maxDistance", &O::ssr, &S::maxDistance, 1.0, 10000.0,
            "longest reflected ray in metres: shorter is cheaper and fades distant reflections"),
        row("ssr.edgeFade", &O::ssr, &S::edgeFade, 0.0, 0.5,
            "fade hits whose ray runs off the screen within this fraction of it, measured along "
            "the ray (hides the cut-off; rays leaving through another border keep full "
            "strength)"),
        row("ssr.facingFade", &O::ssr, &S::facingFade, 0.0, 1.0,
            "fade for rays turning back toward the camera, which the screen cannot contain"),
        row("ssr.intensity", &O::ssr, &S::intensity, 0.0, 4.0, "strength of the reflection"),
        // env.*: image-based lighting (render/environment/); the knobs re-filter once.
        choice("env.source", &O::env, &E::source, kEnvSourceWords,
               "environment light: the built-in sky (no sun disc: the sun is a light), the --env "
               "FILE.hdr image, or none (only the scene's lights, no environment textures)"),
        row("env.intensity", &O::env, &E::intensity, 0.0, 64.0,
            "times the environment's light, and its background"),
        row("env.rotation", &O::env, &E::rotation, -360.0, 360.0,
            "degrees the environment turns about +Y (applied at lookup: no re-filter)"),
        toggle("env.background", &E::background, &O::env,
               "the background shows the environment (off: flat dark)"),
        row("env.specularSamples", &O::env, &E::specularSamples, 1, 4096,
            "GGX importance samples per texel of the specular prefilter: fewer is a faster "
            "re-filter, noisier glossy reflections"),
        row("env.faceSize", &O::env, &E::faceSize, 8, 1024,
            "texels per side of the specular cubemap: sharper mirror reflections for 4x the "
            "memory and filter time per doubling",
            {"16", "32", "64", "128", "256", "512", "1024"}),
        row("env.mipCount", &O::env, &E::mipCount, 1, 11,
            "specular mips from mirror to roughness 1 (at most log2(env.faceSize) + 1): more "
            "steps between roughnesses"),
        choice("env.irradiance", &O::env, &E::irradiance, kIrradianceWords,
               "diffuse light: 9 spherical-harmonic coefficients (sh) or a 32^2 irradiance "
               "cubemap (map: keeps sharper light changes, costs a texture)"),
        // lights.*: the scene's punctual lights (render/lighting/).
        row("lights.cutoff", &O::lights, &L::cutoff, 1e-6, 1.0,
            "light level where a light without a range stops (also the most it can be off by): "
            "lower reaches further and costs more lights per pixel"),
        // bloom.*: the glow round bright lights, between the HDR composite and the tone map.
        choice("bloom.enabled", &O::bloom, &BloomOptions::enabled, kBloomWords,
               "glow round bright lights: auto when the scene asks for it in its extras (the night "
               "road does), on, or off (no pass, no targets)"),
        row("bloom.intensity", &O::bloom, &BloomOptions::intensity, 0.0, 4.0,
            "how much of the light above the threshold the glow adds back"),
        row("bloom.threshold", &O::bloom, &BloomOptions::threshold, 0.0, 1000.0,
            "linear HDR brightness (max of r, g, b) where the glow starts"),
        row("bloom.knee", &O::bloom, &BloomOptions::knee, 0.0, 1.0,
            "soft knee as a fraction of the threshold: the glow fades in over it (0: a hard cut)"),
        row("bloom.mips", &O::bloom, &BloomOptions::mips, 1, 12,
            "levels of the half-resolution blur chain: each doubles the glow's reach (fewer "
            "where the image is small)"),
        // shadows.*: shadow maps (render/shadows/).
        choice("shadows.lights", &O::shadows, &H::lights, kShadowLightsWords,
               "which lights cast shadows: auto (the file's castShadows flag, else the sun), "
               "all directional and spot lights, or none (no shadow pass, no shadow memory)"),
        row("shadows.cascades", &O::shadows, &H::cascades, 1, 4,
            "shadow cascades of the sun over the view: more keeps near shadows sharp further out"),
        row("shadows.mapSize", &O::shadows, &H::mapSize, 64, 8192,
            "texels per side of each sun cascade: sharper edges for 4 bytes a texel"),
        row("shadows.distance", &O::shadows, &H::distance, 1.0, 10000.0,
            "metres from the eye that the sun's shadows reach"),
        row("shadows.splitLambda", &O::shadows, &H::splitLambda, 0.0, 1.0,
            "cascade split scheme: 0 uniform, 1 logarithmic (more resolution near the eye)"),
        row("shadows.atlasSize", &O::shadows, &H::atlasSize, 64, 8192,
            "texels per side the spot-light shadow atlas may grow to (it holds only the tiles "
            "in use; beyond its tiles the lights nearest the eye cast)"),
        row("shadows.spotTileSize", &O::shadows, &H::spotTileSize, 16, 8192,
            "texels per side of one spot light's shadow in the atlas (fewer fit when larger)"),
        row("shadows.filter", &O::shadows, &H::filter, 0.0, 32.0,
            "soft shadow edge width in texels (PCF); 0 or 1: one hardware-filtered tap"),
        row("shadows.depthBias", &O::shadows, &H::depthBias, 0.0, 16.0,
            "slope-scaled depth bias of the shadow maps: higher removes acne, too high detaches "
            "shadows from their casters"),
        row("shadows.normalOffset", &O::shadows, &H::normalOffset, 0.0, 16.0,
            "receivers looked up this many texels along their normal (removes acne on slopes)"),
        comparison(toggle("shadows.snap", &H::snap, &O::shadows,
                          "snap cascades to whole texels so shadow edges hold still as the "
                          "camera moves (off only to measure the shimmering)")),
        row("lights.clusterThreshold", &O::lights, &L::clusterThreshold, 1, 1000000,
            "point and spot lights from which a compute pass sorts them into clusters of the "
            "view, so each pixel shades only the lights that reach it (fewer: every pixel "
            "loops over all)"),
        toggle("overlay.enabled", &V::enabled, &O::overlay,
               "draw the HUD markers for tracked objects"),
        toggle("overlay.arrows", &V::arrows, &O::overlay,
               "arrows on the safe-area border for objects off screen or behind (off: hide them)"),
        toggle("overlay.labels", &V::labels, &O::overlay,
               "label every marker with its name and distance"),
        toggle("overlay.declutter", &V::declutter, &O::overlay,
               "leave out a label that would overlap a better-ranked marker's label"),
        toggle("overlay.stacking", &V::stacking, &O::overlay,
               "spread arrows that would overlap along the border (off: they may pile up)"),
        choice("overlay.occlusion", &O::overlay, &V::occlusion, kOcclusionWords,
               "on-screen markers behind scene geometry (depth test): hide, dim or show them"),
        row("overlay.occludedAlpha", &O::overlay, &V::occludedAlpha, 0.0, 1.0,
            "opacity of occluded markers with occlusion=dim"),
        row("overlay.staleAlpha", &O::overlay, &V::staleAlpha, 0.0, 1.0,
            "opacity of stale markers: objects not updated for tracking.staleAfter seconds"),
        row("overlay.safeMargin", &O::overlay, &V::safeMargin, 0.0, 1000.0,
            "pixels kept free at every viewport edge; markers there turn into arrows on it"),
        row("overlay.maxMarkers", &O::overlay, &V::maxMarkers, 0, 1000000,
            "most markers shown; the lowest ranked (priority, then distance) are dropped"),
        row("overlay.fadeStart", &O::overlay, &V::fadeStart, 0.0, 1e6,
            "metres: markers start fading beyond this distance"),
        row("overlay.fadeEnd", &O::overlay, &V::fadeEnd, 0.0, 1e6,
            "metres: markers are at overlay.fadeMinAlpha from this distance on"),
        row("overlay.fadeMinAlpha", &O::overlay, &V::fadeMinAlpha, 0.0, 1.0,
            "opacity of distant markers (0 hides everything beyond overlay.fadeEnd)"),
        row("overlay.arrowSize", &O::overlay, &V::arrowSize, 4.0, 128.0,
            "pixels: edge arrow length, also the least spacing between stacked arrows"),
        row("overlay.markerSize", &O::overlay, &V::markerSize, 2.0, 128.0,
            "pixels: radius of the ring around a point marker"),
        row("overlay.textScale", &O::overlay, &V::textScale, 0.5, 4.0,
            "label text size, times the font's"),
        row("overlay.opacity", &O::overlay, &V::opacity, 0.0, 1.0, "opacity of the whole HUD"),
        row("tracking.delay", &O::tracking, &TrackingOptions::delay, 0.0, 10.0,
            "seconds: timed feed objects are shown as they were this long ago, interpolated "
            "between the updates around that time"),
        row("tracking.maxExtrapolation", &O::tracking, &TrackingOptions::maxExtrapolation, 0.0,
            10.0, "seconds past an object's last update that its motion is continued"),
        row("tracking.staleAfter", &O::tracking, &TrackingOptions::staleAfter, 0.0, 3600.0,
            "seconds without an update before a timed feed object is dimmed as stale"),
        row("tracking.removeAfter", &O::tracking, &TrackingOptions::removeAfter, 0.0, 3600.0,
            "seconds without an update before a timed feed object is removed"),
        toggle("stats.timing", &StatsOptions::timing, &O::stats,
               "time every pass (GPU timer queries, or glFinish + CPU clock on llvmpipe); costs a "
               "stall"),
        // The file's own lists, by index (their names come from the file, not this table):
        // `cliphud info SCENE` prints them, the panel offers them by name.
        row("scene.animation", &O::scene, &SceneOptions::animation, -1, 65535,
            "which of the file's animations plays: -1 all at once, N only animation N (see "
            "cliphud info SCENE); switching needs no reload"),
        row("scene.variant", &O::scene, &SceneOptions::variant, -1, 65535,
            "KHR_materials_variants: -1 the file's default materials, N variant N's (see "
            "cliphud info SCENE); switching needs no reload"),
    };
    const Options defaults;
    for (SettingSpec& s : t) {
        s.defaultValue = s.read(defaults);
    }
    return t;
}

} // namespace

const std::vector<SettingSpec>& settingSpecs() {
    static const std::vector<SettingSpec> table = makeTable();
    return table;
}

template <> const char* settingWord(Shading v) {
    return wordIn(kShadingWords, v);
}
template <> const char* settingWord(MsaaDepth v) {
    return wordIn(kMsaaDepthWords, v);
}
template <> const char* settingWord(SsrMethod v) {
    return wordIn(kMethodWords, v);
}
template <> const char* settingWord(SsrStage v) {
    return wordIn(kStageWords, v);
}
template <> const char* settingWord(SsrResolution v) {
    return wordIn(kResolutionWords, v);
}
template <> const char* settingWord(SsrSource v) {
    return wordIn(kSourceWords, v);
}
template <> const char* settingWord(SsrDebug v) {
    return wordIn(kDebugWords, v);
}
template <> const char* settingWord(EnvironmentSource v) {
    return wordIn(kEnvSourceWords, v);
}
template <> const char* settingWord(ShadowLights v) {
    return wordIn(kShadowLightsWords, v);
}
template <> const char* settingWord(IrradianceMethod v) {
    return wordIn(kIrradianceWords, v);
}
template <> const char* settingWord(BloomMode v) {
    return wordIn(kBloomWords, v);
}
template <> const char* settingWord(OcclusionMode v) {
    return wordIn(kOcclusionWords, v);
}

} // namespace cliphud
