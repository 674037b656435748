#include "overlay/projection_baseline.h"

namespace cliphud {

BaselineResult projectAndClipBaseline(const glm::vec3& world, const glm::mat4& worldViewProjection,
                                      const Viewport& viewport, float minZ, float maxZ) {
    // Vector4.Transform with the translation row: x*M11 + y*M21 + z*M31 + M41, in float.
    glm::vec4 p = worldViewProjection * glm::vec4(world, 1.0f);

    bool inside = true;
    if (p.x < -p.w) {
        p.x = -p.w;
        inside = false;
    }
    if (p.x > p.w) {
        p.x = p.w;
        inside = false;
    }
    if (p.y < -p.w) {
        p.y = -p.w;
        inside = false;
    }
    if (p.y > p.w) {
        p.y = p.w;
        inside = false;
    }
    if (p.z < 0.0f) {
        p.z = 0.0f;
        inside = false;
    }
    if (p.z > p.w) {
        p.z = p.w;
        inside = false;
    }

    p.x = p.x / p.w;
    p.y = p.y / p.w;
    p.z = p.z / p.w;

    // The C# literals 1.0 and 0.5 are double: the scaling runs in double, then casts to float.
    BaselineResult r;
    r.screen.x = float(((double(p.x) + 1.0) * 0.5) * double(viewport.width)) + viewport.x;
    r.screen.y = float(((1.0 - double(p.y)) * 0.5) * double(viewport.height)) + viewport.y;
    r.depth = (p.z * (maxZ - minZ)) + minZ;
    r.wasInside = inside;
    return r;
}

} // namespace cliphud
