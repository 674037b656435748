#pragma once
// View-frustum culling of world-space boxes against the planes of a view-projection matrix
// (OpenGL clip space). Conservative: a box is culled only when it lies wholly outside one plane.

#include "render/scene/scene.h"

#include <array>

namespace cliphud {

class Frustum {
public:
    explicit Frustum(const glm::mat4& viewProj, bool infiniteFar = false);
    bool intersects(const Bounds& box) const;

private:
    std::array<glm::vec4, 6> mPlanes; // ax + by + cz + d >= 0 inside
    int mPlaneCount = 6;
};

} // namespace cliphud
