#include "render/frustum.h"

namespace cliphud {

Frustum::Frustum(const glm::mat4& m, bool infiniteFar) {
    // Gribb & Hartmann: planes are sums and differences of the matrix rows.
    glm::vec4 r0{m[0][0], m[1][0], m[2][0], m[3][0]};
    glm::vec4 r1{m[0][1], m[1][1], m[2][1], m[3][1]};
    glm::vec4 r2{m[0][2], m[1][2], m[2][2], m[3][2]};
    glm::vec4 r3{m[0][3], m[1][3], m[2][3], m[3][3]};
    mPlanes = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
    // With an infinite far plane the last plane degenerates; leave it out.
    mPlaneCount = infiniteFar ? 5 : 6;
}

bool Frustum::intersects(const Bounds& box) const {
    if (box.empty) {
        return false;
    }
    for (int i = 0; i < mPlaneCount; ++i) {
        const glm::vec4& p = mPlanes[std::size_t(i)];
        // The box corner furthest along the plane normal.
        glm::vec3 far{p.x >= 0 ? box.max.x : box.min.x, p.y >= 0 ? box.max.y : box.min.y,
                      p.z >= 0 ? box.max.z : box.min.z};
        if (glm::dot(glm::vec3(p), far) + p.w < 0.0f) {
            return false;
        }
    }
    return true;
}

} // namespace cliphud
