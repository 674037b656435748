#pragma once
// Which lights cast shadows this frame, and why (no GL). A light casts when the file's
// castShadows flag says so, else by default the sun does (every directional light, and the
// built-in sun of a scene without lights) and point and spot lights do not; shadows.lights=all
// or none overrides both. Point lights never cast: their shadows would need a cube map (six
// depth passes per light) and the road scenes' lamps and headlights are spot lights; a point
// light the file marks is reported as casting none, with that reason.
// Then a casting light renders a map only when its light volume holds a visible receiver: for a
// spot light, some visible draw's bounds meet its cone (its range-deep frustum); for the sun,
// some visible draw lies within shadows.distance of the eye.

#include "render/lighting/light_list.h"
#include "render/options.h"
#include "render/scene/scene.h"

#include <string>
#include <vector>

namespace cliphud {

struct ShadowChoice {
    int light = 0; // GPU light index (light_list.h)
    std::string name;
    Light::Type type = Light::Type::Directional;
    bool casts = false;    // the file, the default or the setting makes it cast
    bool receivers = true; // casts, and its volume holds a visible receiver (or no view known)
    std::string why;       // why it casts or not ("the file's castShadows=true", ...)
    bool renders() const { return casts && receivers; }
};

struct ShadowSelection {
    std::vector<ShadowChoice> lights; // one per GPU light, in GPU light order
    int directional() const;          // directional lights that render a map this frame
    int spots() const;                // spot lights that do
};

// From the scene and the settings only (what `cliphud info` prints).
ShadowSelection chooseShadowCasters(const Scene& scene, const ShadowOptions& options);

// What the view sees: the world bounds of the visible draws, and the eye.
struct ShadowReceivers {
    std::vector<Bounds> visible;
    glm::vec3 eye{0.0f};
};

// Marks the casting lights whose volume holds no visible receiver; `lights` are this frame's
// packed lights (packLights), for the spot lights' placement.
void findReceivers(ShadowSelection& selection, const std::vector<GpuLight>& lights,
                   const ShadowReceivers& receivers, const ShadowOptions& options);

// The view-projection of a spot light's shadow: a perspective frustum round its cone, as deep as
// its range.
glm::mat4 spotShadowViewProj(const GpuLight& light);

// The "shadow-cascades" and "shadow-spots" reasons for the frame plan (`runs` set when some
// light renders).
struct ShadowPassReason {
    bool runs = false;
    std::string why;
};
ShadowPassReason cascadesReason(const ShadowSelection& s, const ShadowOptions& options);
ShadowPassReason spotsReason(const ShadowSelection& s, const ShadowOptions& options);

} // namespace cliphud
