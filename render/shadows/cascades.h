#pragma once
// Cascaded shadow maps for a directional light, fitted to the view (no GL). The view's depth up
// to shadows.distance is split between a uniform and a logarithmic scheme (lambda 0: uniform,
// 1: logarithmic, as in Zhang et al.'s practical split scheme), and each slice of the view
// frustum is covered by its bounding sphere: a sphere's size does not change as the camera
// turns, so neither does the size of a shadow-map texel. The light-space centre is then snapped
// to whole texels, so the texel grid stays fixed in the world while the camera moves, and a
// shadow edge falls on the same texels frame after frame instead of shimmering.

#include "render/camera.h"
#include "render/scene/scene.h"

#include <glm/glm.hpp>

#include <vector>

namespace cliphud {

// count + 1 view depths from zNear to zFar: cascade i covers [splits[i], splits[i + 1]].
std::vector<float> cascadeSplits(float zNear, float zFar, int count, float lambda);

struct CascadeFit {
    glm::mat4 view;     // rotation toward the light's direction about the world origin
    glm::mat4 viewProj; // world to the cascade's clip space
    glm::vec3 centre;   // the slice's bounding sphere, world space (before snapping)
    float radius = 0.0f;
    float texelWorld = 0.0f; // metres per shadow-map texel
};

// The cascade round the view slice [zNear, zFar] of `camera` (aspect: the viewport's), for a
// light travelling along `lightDirection`, with a map of mapSize^2 texels. Its depth range takes
// in `casters` (the scene's bounds) between the light and the slice, so casters off screen still
// cast into it. `snap` off leaves the centre where the sphere is (to measure shimmering).
CascadeFit fitCascade(const Camera& camera, float aspect, float zNear, float zFar,
                      const glm::vec3& lightDirection, int mapSize, const Bounds& casters,
                      bool snap);

// The light's rotation: a view matrix looking along `lightDirection` from the world origin.
glm::mat4 lightRotation(const glm::vec3& lightDirection);

} // namespace cliphud
