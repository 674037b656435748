#include "render/shadows/shadow_casters.h"

#include "render/frustum.h"
#include "render/settings.h"
#include "render/shadows/shadow_layout.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

const char* typeName(Light::Type t) {
    return t == Light::Type::Directional ? "directional"
           : t == Light::Type::Point     ? "point"
                                         : "spot";
}

// The squared distance from `p` to the box (0 inside).
float distanceSquared(const Bounds& b, const glm::vec3& p) {
    const glm::vec3 d = glm::max(glm::max(b.min - p, p - b.max), glm::vec3(0.0f));
    return glm::dot(d, d);
}

} // namespace

int ShadowSelection::directional() const {
    return int(std::count_if(lights.begin(), lights.end(), [](const ShadowChoice& c) {
        return c.renders() && c.type == Light::Type::Directional;
    }));
}

int ShadowSelection::spots() const {
    return int(std::count_if(lights.begin(), lights.end(), [](const ShadowChoice& c) {
        return c.renders() && c.type == Light::Type::Spot;
    }));
}

ShadowSelection chooseShadowCasters(const Scene& scene, const ShadowOptions& options) {
    ShadowSelection s;
    if (scene.lights.empty()) {
        ShadowChoice sun;
        sun.name = "built-in sun";
        sun.casts = options.lights != ShadowLights::None;
        sun.why = options.lights == ShadowLights::None ? "shadows.lights=none"
                  : options.lights == ShadowLights::All
                      ? "shadows.lights=all"
                      : "the default: the built-in sun casts (the scene has no lights)";
        s.lights.push_back(sun);
        return s;
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        ShadowChoice c;
        c.light = int(i);
        c.name = l.name.empty() ? "light " + std::to_string(i) : l.name;
        c.type = l.type;
        if (options.lights == ShadowLights::None) {
            c.why = "shadows.lights=none";
        } else if (options.lights == ShadowLights::All) {
            c.casts = true;
            c.why = "shadows.lights=all";
        } else if (l.castShadows) {
            c.casts = *l.castShadows;
            c.why = std::string("the file's castShadows=") + (c.casts ? "true" : "false");
        } else {
            c.casts = l.type == Light::Type::Directional;
            c.why = c.casts ? "the default: the sun casts"
                            : std::string("the default: ") + typeName(l.type) + " lights cast none";
        }
        if (c.casts && l.type == Light::Type::Point) {
            c.casts = false;
            c.why += "; but point lights cast none (no cube-map shadows)";
        }
        if (c.casts && l.node < 0) {
            c.casts = false;
            c.why += "; but no node places it";
        }
        s.lights.push_back(c);
    }
    return s;
}

glm::mat4 spotShadowViewProj(const GpuLight& light) {
    const glm::vec3 position(light.position);
    const glm::vec3 forward = glm::normalize(glm::vec3(light.direction));
    const float range = std::max(light.direction.w, 1e-3f);
    // cone.x = 1 / (cosInner - cosOuter), cone.y = -cosOuter * cone.x (light_list.cpp).
    const float cosOuter = light.cone.x != 0.0f ? -light.cone.y / light.cone.x : 0.7071f;
    const float outer = std::acos(std::clamp(cosOuter, 0.0f, 1.0f));
    // The square frustum holds the round cone; a little wider so the filter at the cone's edge
    // reads inside the tile. At most 170 degrees: a wider cone is a hemisphere in all but name.
    const float fov = std::min(2.0f * outer * 1.05f + 0.02f, glm::radians(170.0f));
    const glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const float zNear = std::max(0.02f, range * 1e-3f);
    return glm::perspective(fov, 1.0f, zNear, range) *
           glm::lookAt(position, position + forward, up);
}

void findReceivers(ShadowSelection& selection, const std::vector<GpuLight>& lights,
                   const ShadowReceivers& receivers, const ShadowOptions& options) {
    for (ShadowChoice& c : selection.lights) {
        if (!c.casts || std::size_t(c.light) >= lights.size()) {
            continue;
        }
        const GpuLight& g = lights[std::size_t(c.light)];
        if (g.position.w < 0.0f) {
            c.receivers = false;
            continue;
        }
        if (c.type == Light::Type::Directional) {
            const float reach = options.distance * options.distance;
            c.receivers = std::any_of(
                receivers.visible.begin(), receivers.visible.end(), [&](const Bounds& b) {
                    return !b.empty && distanceSquared(b, receivers.eye) <= reach;
                });
        } else {
            const Frustum volume(spotShadowViewProj(g));
            const glm::vec3 p(g.position);
            const float range = g.direction.w;
            c.receivers = std::any_of(
                receivers.visible.begin(), receivers.visible.end(), [&](const Bounds& b) {
                    return !b.empty && distanceSquared(b, p) <= range * range &&
                           volume.intersects(b);
                });
        }
    }
}

ShadowPassReason cascadesReason(const ShadowSelection& s, const ShadowOptions& options) {
    ShadowPassReason r;
    int casting = 0;
    for (const ShadowChoice& c : s.lights) {
        casting += c.casts && c.type == Light::Type::Directional ? 1 : 0;
    }
    const int rendering = s.directional();
    r.runs = rendering > 0;
    if (casting == 0) {
        r.why = options.lights == ShadowLights::None ? "shadows.lights=none"
                                                     : "no directional light casts shadows";
    } else if (rendering == 0) {
        r.why = "no visible receiver within shadows.distance=" +
                formatSettingNumber(double(options.distance)) + " m";
    } else {
        r.why = std::to_string(rendering) + " directional light" + (rendering > 1 ? "s" : "") +
                ": " + std::to_string(options.cascades) + " cascade" +
                (options.cascades > 1 ? "s" : "") + " of " + std::to_string(options.mapSize) +
                "^2 over " + formatSettingNumber(double(options.distance)) + " m";
    }
    return r;
}

ShadowPassReason spotsReason(const ShadowSelection& s, const ShadowOptions& options) {
    ShadowPassReason r;
    int casting = 0;
    for (const ShadowChoice& c : s.lights) {
        casting += c.casts && c.type == Light::Type::Spot ? 1 : 0;
    }
    const int rendering = s.spots();
    r.runs = rendering > 0;
    if (casting == 0) {
        r.why = options.lights == ShadowLights::None ? "shadows.lights=none"
                                                     : "no spot light casts shadows";
    } else if (rendering == 0) {
        r.why = "no visible receiver in the cone of any of the " + std::to_string(casting) +
                " casting spot light" + (casting > 1 ? "s" : "");
    } else {
        const SpotAtlas atlas = spotAtlas(options, rendering);
        r.why = std::to_string(rendering) + " of " + std::to_string(casting) +
                " casting spot light" + (casting > 1 ? "s" : "") +
                " light visible receivers: " + std::to_string(atlas.placed) + " tile" +
                (atlas.placed > 1 ? "s" : "") + " of " + std::to_string(atlas.tile) + "^2 in a " +
                std::to_string(atlas.size.x) + "x" + std::to_string(atlas.size.y) + " atlas" +
                (atlas.placed < rendering ? " (the nearest to the eye; the rest do not fit)" : "");
    }
    return r;
}

} // namespace cliphud
