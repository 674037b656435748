#pragma once
// Which passes a frame calls for, and why, from the scene's content and the settings alone (no
// GL): the renderer builds its frame graph from this, and `cliphud info` prints it.
//   forward        always: draws the scene
//   msaa-resolve   only with render.msaa > 1
//   ssr            only with ssr.enabled and at least one visible reflective material
//   tonemap        always: HDR to display
//   present        always: copy into the output
//   overlay-occlusion  with the overlay, unless overlay.occlusion=show: markers' depth test
//   overlay        only with overlay.enabled and at least one tracked object

#include "render/scene/scene.h"
#include "render/settings.h"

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
    bool ssr = false;
    bool overlay = false;
    bool overlayOcclusion = false;
    std::vector<PassDecision> decisions; // every pass the renderer knows, in order
    std::string reason(const std::string& pass) const;
};

// A material reflects when extras force it, else when its roughness factor is under the cut-off.
bool materialReflects(const Material& material, float roughnessCutoff);

// visibleMaterials: material indices drawn this frame; null means every material some node
// uses (what `cliphud info` reports without a camera). trackedObjects: how many the HUD has.
// deviceMaxSamples: the most MSAA samples the GPU takes; render.msaa above it is lowered to it.
FramePlan planFrame(const Scene& scene, const Settings& settings,
                    const std::vector<int>* visibleMaterials, std::size_t trackedObjects,
                    int deviceMaxSamples = 8);

} // namespace cliphud
