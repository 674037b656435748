#pragma once

// The screen rectangle that frames an oriented box: the HUD bracket of a tracked object with
// extent (TrackedObject: position, orientation, halfExtent).
//
// Contract:
//  * The box is centre + R * (+-halfExtent), R the rotation of `orientation` (object to world;
//    normalised here, so any non-zero quaternion turns the box without scaling it). A negative
//    half extent counts as 0; a zero one on some axes makes the box flat (a sign) or a segment.
//  * The rectangle is the screen bound of the part of the box the camera can see: the box is
//    clipped in clip space against the near plane (of the DepthConvention) and the four side
//    planes |x| <= w, |y| <= w, and the min/max taken over what is left. So a box partly behind
//    the camera (a truck in the next lane, half beside the driver) gets the finite rectangle of
//    its visible part, reaching the screen edge on its own side; no corner behind the eye can
//    throw it across the screen. The far plane is not clipped (a box straddling it keeps its
//    far part, which the projection of its centre decides about anyway).
//  * Because the side planes are clipped, the rectangle lies within the viewport (clamped for
//    rounding); it is exact in double precision from the float inputs, then rounded to float
//    pixels. A camera inside the box gets the whole viewport.
//  * Returns false (no rectangle) when no part of the box is in the view volume (entirely behind
//    the camera, off screen), when all half extents are 0 (a point marker), or when any input is
//    not finite (NaN or Inf in the position, extent, orientation, matrix or viewport), when the
//    quaternion is zero, or the viewport has no area.
//  * Cost: per frame, the constructor turns the matrix into double and the view volume into
//    world-space planes; per box, a sphere test against those planes rejects boxes well outside,
//    boxes wholly inside take the 8 projected corners, and only boxes that straddle a plane are
//    clipped (6 faces, Sutherland-Hodgman against the planes they straddle).

#include "overlay/projection.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cmath>

namespace cliphud {

struct BoxBounds {
    glm::vec2 min{0.0f}, max{0.0f}; // px, top-left origin, y down, within the viewport
    bool clipped = false;           // a plane cut the box (some of it is out of view)
};

class BoxProjector {
public:
    BoxProjector(const glm::mat4& viewProj, const Viewport& viewport,
                 DepthConvention depth = DepthConvention::NegativeOneToOne);

    // False when no part of the box is in view or the input is unusable; see the contract.
    bool bound(const glm::vec3& centre, const glm::quat& orientation, const glm::vec3& halfExtent,
               BoxBounds& out) const;

    // False only when a sphere of this radius around centre lies wholly outside one of the view
    // volume's planes, so no box within it can show (bound() would return false). A cheap
    // float filter for callers with many boxes out of view; true for NaN.
    bool sphereMayShow(const glm::vec3& centre, float radius) const {
        const float scale = std::fabs(centre.x) + std::fabs(centre.y) + std::fabs(centre.z);
        for (const glm::vec4& p : mWorldPlanesFloat) {
            const float distance = p.x * centre.x + p.y * centre.y + p.z * centre.z + p.w;
            // Float rounding of the distance is below 4 ulps of its terms; 1e-5 covers it twice.
            if (distance + radius * (1.0f + 1e-5f) + 1e-5f * (scale + std::fabs(p.w)) < 0.0f) {
                return false;
            }
        }
        return true;
    }

    static constexpr int kPlanes = 5; // left, right, bottom, top, near

private:
    glm::dmat4 mMatrix{1.0};
    glm::dvec4 mClipPlanes[kPlanes];  // over clip (x, y, z, w): inside where dot >= 0
    glm::dvec4 mWorldPlanes[kPlanes]; // the same over world (x, y, z, 1), unit normals
    glm::vec4 mWorldPlanesFloat[kPlanes];
    double mVx = 0.0, mVy = 0.0, mWidth = 0.0, mHeight = 0.0;
    bool mUsable = false;
};

// One box without keeping the projector (tests, one-off callers).
bool orientedBoxBounds(const glm::vec3& centre, const glm::quat& orientation,
                       const glm::vec3& halfExtent, const glm::mat4& viewProj,
                       const Viewport& viewport, DepthConvention depth, BoxBounds& out);

} // namespace cliphud
