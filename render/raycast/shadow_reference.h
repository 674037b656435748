#pragma once
// Exact hard shadows for one light, seen from a camera: per pixel, the camera ray's nearest
// surface (TriangleBvh) and whether anything lies between it and the light. The reference that
// shadow maps (which approximate this with a depth image of limited resolution and a filter)
// are measured against; CPU only, so it cannot share a bug with the GPU path.

#include "render/camera.h"
#include "render/raycast/triangle_bvh.h"

#include <vector>

namespace cliphud {

struct ReferenceLight {
    bool directional = true;
    glm::vec3 position{0.0f};  // point or spot
    glm::vec3 direction{0.0f}; // directional: the direction the light travels
    // Directional: the angular radius of the light's disc (the sun's is 0.267 degrees), whose
    // penumbra the reference then resolves with 64 stratified rays; 0 is a point-like light.
    float angularRadius = 0.0f;
};

struct ReferenceShadows {
    int width = 0;
    int height = 0;
    // Row 0 at the bottom, as GL reads images back: 1 lit, 0 in shadow (between: the share of
    // a disc light's rays that get through), -1 where the pixel sees no surface or its surface
    // faces away from the light (no shadow question to ask).
    std::vector<float> visibility;
};

ReferenceShadows referenceShadows(const TriangleBvh& bvh, const Camera& camera, int width,
                                  int height, const ReferenceLight& light);

} // namespace cliphud
