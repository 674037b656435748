#pragma once
// The scene's punctual lights as the shaders read them: one GpuLight per entry of Scene::lights,
// in that order (GPU light i is scene.lights[i], so per-light data kept elsewhere can use the
// same index), or the scene's built-in sun as light 0 when it has none. A light no node places
// is kept, switched off, so the indices still match. Every point and spot light leaves with a
// finite range, which is what light culling bounds it by.

#include "render/options.h"
#include "render/scene/scene.h"

#include "render/gl/handle.h"

#include <cstddef>
#include <vector>

namespace cliphud {

// std430 layout of PunctualLight in shaders/punctual_lights.glsl.
struct GpuLight {
    glm::vec4 position;  // world xyz; w: 0 directional, 1 point, 2 spot, -1 off
    glm::vec4 direction; // unit direction the light travels; w: range (directional: 0)
    glm::vec4 radiance;  // colour * intensity; w: unused
    glm::vec4 cone;      // spot: x scale, y offset of the angular attenuation; z: shadow
                         // record (-1: casts none); w: unused
};
static_assert(sizeof(GpuLight) == 64, "GpuLight must match PunctualLight's std430 layout");

// How far a point or spot light reaches. The file's range where it gives one (KHR_lights_punctual
// makes the light zero there); else the distance at which its brightest channel's
// intensity / d^2 falls to `cutoff`. The range window (1 - (d/range)^4) / d^2 then differs
// from the unbounded 1 / d^2 by at most intensity / range^2 = cutoff anywhere, so the cut-off is
// also the largest error the bound introduces. 0 for a directional light (everywhere).
float effectiveRange(const Light& light, float cutoff);

// Scene::lights, placed by their nodes' current world matrices.
std::vector<GpuLight> packLights(const Scene& scene, const LightingOptions& options);

// The packed lights in a storage buffer, regrown when the count outgrows it.
class LightBuffer {
public:
    void upload(const std::vector<GpuLight>& lights);
    // Binds the lights to shader storage binding `binding`.
    void bind(GLuint binding) const;
    int count() const { return mCount; }
    std::size_t byteSize() const { return mCapacity * sizeof(GpuLight); }

private:
    gl::BufferHandle mBuffer;
    std::size_t mCapacity = 0;
    int mCount = 0;
};

} // namespace cliphud
