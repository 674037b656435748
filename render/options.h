#pragma once
// The typed value of every run-time setting: one struct per group of the settings table
// (render.*, view.*, ssr.*, env.*, bloom.*, overlay.*, stats.*, scene.*), one member per row. Code
// reads these members; only the settings room (settings.h, settings_table.cpp) knows the dotted
// keys. The defaults here are the settings' defaults, and the reasons for them sit beside them.

#include "overlay/overlay_options.h"
#include "overlay/tracking_options.h"
#include "shaders/ssr_interface.h"

namespace cliphud {

// How a multisampled depth buffer becomes the single depth that SSR marches.
enum class MsaaDepth {
    Closest,     // the closest sample: no halos
    FirstSample, // sample 0
    Average,     // the mean: a depth where no surface is; kept to measure the halos it makes
};

// Where the scene's punctual lights are shaded.
enum class Shading {
    Forward,  // in the forward pass's fragment shader, per drawn fragment
    Deferred, // opaque base-lobe pixels in a compute pass over their surface data (single-sample)
};

struct RenderOptions {
    int msaa = 1; // samples per pixel: 1, 2, 4 or 8
    MsaaDepth msaaDepth = MsaaDepth::Closest;
    Shading shading = Shading::Forward;
    float exposure = 1.0f;
    bool culling = true; // skip nodes outside the view frustum
    // MSFT_lod objects: draw the level their screen coverage, times lodScale, calls for (off:
    // always the finest level).
    bool lod = true;
    float lodScale = 1.0f;
    // POINTS primitives: pixels at 720 image rows, scaled with the image height, at least 1.
    float pointSize = 4.0f;
};

// The framed view of a file without a camera of its own (render/view_framing.h): a three-quarter
// view of the bounds, turned and moved by these. Zero and one: that view itself.
struct ViewOptions {
    float yaw = 0.0f;      // degrees round the bounds' vertical axis, positive counter-clockwise
                           // seen from above (180: the other side)
    float pitch = 0.0f;    // degrees up from the three-quarter view's own elevation
    float distance = 1.0f; // times the distance at which the whole bounds just fit
};

// The march an SSR ray takes; each value is the shader's METHOD define (ssr_interface.h).
enum class SsrMethod {
    Linear = SSR_METHOD_LINEAR, // the fixed-step march
    Refine = SSR_METHOD_REFINE, // the fixed-step march, then a binary search
    Dda = SSR_METHOD_DDA,       // perspective-correct screen-space DDA
    HiZ = SSR_METHOD_HIZ,       // traversal of a closest-depth pyramid
    Planar = SSR_METHOD_PLANAR, // no ray: the exact mirror render
};
enum class SsrStage { Compute, Fragment };
enum class SsrResolution { Full, Half };
enum class SsrSource { Current, Previous };
// What the composite shows; each value is its uView (ssr_interface.h).
enum class SsrDebug {
    None = SSR_VIEW_NONE,
    Reflection = SSR_VIEW_REFLECTION,
    Confidence = SSR_VIEW_CONFIDENCE,
    Steps = SSR_VIEW_STEPS,
    Difference = SSR_VIEW_DIFFERENCE,
};

struct SsrOptions {
    bool enabled = true;
    float roughnessCutoff = 0.3f;
    int maxSteps = 64;
    float stepSize = 0.5f; // view-space metres per step (linear, refine)
    // From `cliphud bench ssr` (assets/bench/ssr.md): Hi-Z at 64 steps reflects the most of what
    // is on screen (coverage, PSNR) with a third of the linear march's depth fetches.
    SsrMethod method = SsrMethod::HiZ;
    SsrStage stage = SsrStage::Compute;
    float stride = 2.0f; // dda: pixels per step
    float jitter = 1.0f;
    // From `cliphud bench ssr`: with ssr-resolve, half resolution is as accurate on what is on
    // screen as full resolution (within a dB either way) for about 40% of the depth reads.
    SsrResolution resolution = SsrResolution::Half;
    SsrSource source = SsrSource::Current;
    bool reprojection = true; // with the previous-frame source
    SsrDebug debug = SsrDebug::None;
    float thickness = 0.6f;
    // 1000 m, the road scene's far plane: at 120 m rays missed the buildings further down the
    // road that are on screen (`cliphud bench ssr`); Hi-Z and the DDA pay per screen cell, not
    // per metre, and the linear march stops at its steps long before.
    float maxDistance = 1000.0f;
    float edgeFade = 0.12f;
    float facingFade = 0.3f;
    float intensity = 1.0f;
};

// Where the image-based lighting comes from (render/environment/).
enum class EnvironmentSource {
    Sky,  // the procedural sky of the scene (sky_radiance.glsl) without its sun disc
    File, // the --env FILE.hdr image; without one, nothing (as none)
    None, // no environment: no textures, no prefilter, only the scene's lights
};
// How the diffuse irradiance is kept: 9 spherical-harmonic coefficients or a small cubemap.
enum class IrradianceMethod { Sh, Map };

struct EnvironmentOptions {
    EnvironmentSource source = EnvironmentSource::Sky;
    float intensity = 1.0f; // times the environment's radiance, lighting and background alike
    float rotation = 0.0f;  // degrees about +Y; applied at lookup, so turning it re-filters nothing
    bool background = true; // false: a flat dark background instead of the environment
    // Prefilter knobs, chosen from `cliphud bench ibl`'s front (assets/bench/ibl.md): 256
    // samples halve the glossy error of 64 against the Monte Carlo reference (a sunny HDR image
    // and the sky alike) for a one-off re-filter; a larger face or more mips buy nothing
    // measurable; the irradiance map is 25x closer than SH9 under a small bright sun (5x
    // under the sky) for 48 KiB.
    int specularSamples = 256; // GGX importance samples per texel of every mip but the sharp one
    int faceSize = 128;        // texels per side of the specular cubemap's mip 0
    int mipCount = 6;          // specular mips (roughness = mip / (mipCount - 1)), at most
                               // log2(faceSize) + 1
    IrradianceMethod irradiance = IrradianceMethod::Map;
};

// Punctual lights (render/lighting/).
struct LightingOptions {
    // Where a light without a range stops: the intensity / d^2 below which it is cut off, in the
    // scene's light units (the built-in sun gives 3). Also the largest error the cut-off makes
    // at any point (light_list.h); a lower one reaches further, so more lights overlap a pixel.
    float cutoff = 0.01f;
    // Point and spot lights from which the light-cull pass sorts them into clusters of the view
    // (each pixel then shades only its cluster's); with fewer, every pixel loops over all of
    // them, which costs less than the pass and its buffers (measured: cliphud bench lights).
    int clusterThreshold = 8;
};

// Bloom (render/passes/bloom_pass.h): auto runs it when the scene's extras ask for it.
enum class BloomMode { Auto, On, Off };

struct BloomOptions {
    BloomMode enabled = BloomMode::Auto;
    // What of the thresholded light the halo adds back: 0.1 makes a lamp head's glow read at
    // night without an oncoming car's headlights on the wet asphalt washing out half the frame
    // (night_road.gltf along its drive, looked at in 640x360 and 960x540 renders).
    float intensity = 0.1f;
    float threshold = 1.0f; // linear HDR brightness (max of r, g, b) where bloom starts
    float knee = 0.5f;      // soft knee, as a fraction of the threshold: 0 is a hard cut
    int mips = 6;           // levels of the half-resolution chain: each doubles the halo's reach
};

// Which lights cast shadows (render/shadows/shadow_casters.h).
enum class ShadowLights {
    Auto, // the file's castShadows flag where it has one, else the sun casts and the rest not
    All,  // every directional and spot light (point lights never: no cube maps)
    None, // no light: no shadow pass, no shadow texture
};

// Shadow maps (render/shadows/): cascades for directional lights, an atlas for spot lights.
// Map size, cascades and filter from `cliphud bench shadows` (assets/bench/shadows.md, against
// ray-cast shadows of the sun's disc): 1024 px, 3 cascades, filter 1 is on the error/time front
// at 0.45% mean error, against 0.43% for 2048 px with filter 3 at twice the time and four times
// the memory; a wider filter buys no accuracy (the sun's own penumbra is narrower).
struct ShadowOptions {
    ShadowLights lights = ShadowLights::Auto;
    int cascades = 3;          // view-fitted cascades per directional light, 1-4
    int mapSize = 1024;        // texels per side of each cascade
    float distance = 80.0f;    // metres from the eye the sun's shadows reach
    float splitLambda = 0.75f; // 0: uniform splits, 1: logarithmic
    int atlasSize = 4096;      // texels per side the spot-light atlas may grow to
    int spotTileSize = 512;    // texels per side of one spot light's tile in the atlas
    float filter = 1.0f;       // PCF width in texels; 0 or 1: one hardware-filtered tap
    float depthBias = 1.5f;    // glPolygonOffset factor and units of the depth passes
    float normalOffset = 1.0f; // receivers moved along their normal, in shadow-map texels
    bool snap = true;          // cascades snapped to whole texels (off: to measure shimmering)
};

struct StatsOptions {
    bool timing = false; // time every pass (costs a stall per pass)
};

// What of a loaded file is shown, where switching needs no reload: its animations and its
// KHR_materials_variants variant. Indices into the file's lists (`cliphud info` prints them);
// the scene itself is chosen at load time (--scene), as switching it means a reload.
struct SceneOptions {
    int animation = -1; // -1: every animation at once; N: only animation N
    int variant = -1;   // -1: the file's default materials; N: variant N's
};

struct Options {
    RenderOptions render;
    ViewOptions view;
    SsrOptions ssr;
    EnvironmentOptions env;
    LightingOptions lights;
    BloomOptions bloom;
    ShadowOptions shadows;
    OverlayOptions overlay;
    TrackingOptions tracking;
    StatsOptions stats;
    SceneOptions scene;
};

} // namespace cliphud
