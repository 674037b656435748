#pragma once
// Which passes a frame runs, and why, from the scene's content, the options and the view alone
// (no GL). It names every pass the renderer can build; the renderer builds exactly the passes it
// marks as running (renderer.cpp walks it), and `cliphud info` and the stats file print it.
//   deform             the scene has skinned or morphed draws: their vertices moved once for
//                      every pass that draws them
//   env-prefilter      the environment (env.source, its image, the prefilter knobs) differs
//                      from the one the renderer holds: prefiltered once, on that frame only
//   shadow-cascades    a casting directional light (shadow_casters.h) with a visible receiver
//                      within shadows.distance: its cascades' depth
//   shadow-spots       a casting spot light whose cone holds a visible receiver: its atlas tile
//   light-cull         the scene has at least lights.clusterThreshold point and spot lights:
//                      they are sorted into clusters of the view for the forward pass
//   forward            always: draws the scene
//   deferred-lighting  render.shading=deferred in a single-sample frame: the lights on the
//                      opaque base-lobe pixels, in a compute pass over their surface data
//   forward-blend      deferred-lighting runs, blended materials are visible and transmission
//                      does not run: the blended draws, after the opaque pixels are lit
//   transmission-copy  a visible transmissive material (KHR_materials_transmission): the opaque
//                      scene's colour copied into a mip chain for the refraction to read
//   transmission       the same: the transmissive draws (then the blended ones) over the copy
//   msaa-resolve       render.msaa > 1
//   light-cull-planar  light-cull and forward-planar run: the mirrored view's clusters
//   forward-planar     SSR runs with ssr.method=planar or ssr.debug=difference: the scene mirrored
//   hiz-build          SSR runs with ssr.method=hiz: the closest-depth pyramid
//   ssr-trace          SSR runs with a marching method
//   ssr-resolve        ssr-trace at ssr.resolution=half with a debug view: each pixel's hit
//   ssr-composite      ssr.enabled and a visible reflective material: reflections added (at
//                      half resolution without a debug view, each pixel's hit resolved there)
//   ssr-history        SSR runs with ssr.source=previous: this frame kept for the next
//   bloom              bloom.enabled=on, or auto and the scene's extras ask for it: the glow
//                      round bright lights added to the HDR colour
//   tonemap, present   always: HDR to display, into the output
//   overlay-occlusion  the overlay runs, overlay.occlusion is not show, and some marker is on
//                      screen: the markers' depth test
//   overlay            overlay.enabled and at least one tracked object

#include "render/environment/environment_request.h"
#include "render/options.h"
#include "render/scene/scene.h"
#include "render/shadows/shadow_casters.h"

#include <string>
#include <vector>

namespace cliphud {

struct PassDecision {
    std::string pass;
    bool runs = false;
    std::string why;
};

struct FramePlan {
    int samples = 1;
    bool ssr = false;                    // the SSR passes run (ssr-composite and what feeds it)
    bool resolveInComposite = false;     // ssr-composite resolves the half-resolution hits itself
    bool transmission = false;           // transmission-copy and transmission run
    bool deferredLighting = false;       // deferred-lighting runs
    bool lightCulling = false;           // light-cull runs
    EnvironmentRequest environment;      // what this frame lights with (no source: none)
    std::vector<PassDecision> decisions; // every pass the renderer knows, in order
    bool runs(const std::string& pass) const;
    std::string reason(const std::string& pass) const;
};

// A material reflects when extras force it, else when its roughness factor is under the cut-off;
// a transmissive one never does (its pixels show the refraction, drawn after the copy), nor an
// unlit one (KHR_materials_unlit).
bool materialReflects(const Material& material, float roughnessCutoff);

// The scene's lights by type; an unplaced one (no node) sheds no light and counts apart.
struct LightCounts {
    int directional = 0;
    int point = 0;
    int spot = 0;
    int unplaced = 0;
    int culled() const { return point + spot; }
};
LightCounts countLights(const Scene& scene);

// What the plan knows of the view; without one (`cliphud info`) every used material counts.
struct PlanView {
    // Material indices drawn this frame; null means every material some node uses.
    const std::vector<int>* visibleMaterials = nullptr;
    std::size_t trackedObjects = 0; // how many the HUD has
    // On-screen markers the depth test would probe; negative when unknown (no camera).
    long occlusionProbes = -1;
    int deviceMaxSamples = 8; // render.msaa above it is lowered to it
    // The --env image (env.source=file), and the environment the renderer has prefiltered
    // (null: none yet, as on a first frame or in `cliphud info`).
    std::shared_ptr<const FloatImage> environmentFile;
    const EnvironmentRequest* environmentHeld = nullptr;
    // The lights that cast, with their receivers found (findReceivers); null: chosen from the
    // scene and settings alone, every casting light counted as having receivers.
    const ShadowSelection* shadows = nullptr;
};

FramePlan planFrame(const Scene& scene, const Options& options, const PlanView& view);

// Shorthand for planFrame with only those parts of the view.
FramePlan planFrame(const Scene& scene, const Options& options,
                    const std::vector<int>* visibleMaterials, std::size_t trackedObjects);

} // namespace cliphud
