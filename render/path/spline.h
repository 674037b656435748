#pragma once
// The two curves a camera path is made of, in double precision so that paths far from the origin
// (1e7 m) still move smoothly:
// - positions: a centripetal Catmull-Rom segment (alpha = 0.5), which never forms cusps or loops
//   inside a segment, in its Hermite form so that it is evaluated relative to its start point;
// - orientations: squad between unit quaternions on the shortest arc, so the camera never turns
//   the long way round and q and -q (the same rotation) never make it spin.
// Callers pass neighbours that differ from the segment's ends; where a segment has no neighbour
// (the ends of an open path) pass the end itself and a mirrored one is made up.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace cliphud {

// True when a and b are the same point for the spline, relative to their magnitude.
bool samePoint(const glm::dvec3& a, const glm::dvec3& b);

// The point at u in [0, 1] on the segment p1 -> p2 with neighbours p0 (before) and p3 (after).
// A zero-length segment (p1 == p2) stays at p1; a neighbour equal to its end is mirrored.
glm::dvec3 centripetalCatmullRom(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                 const glm::dvec3& p3, double u);

// Spherical interpolation from a to b on the shorter of the two arcs; exact at u = 0 and 1.
glm::dquat slerpShortest(const glm::dquat& a, glm::dquat b, double u);

// Squad's inner control point at q, given its neighbours; each neighbour is first moved into
// q's hemisphere.
glm::dquat squadControl(const glm::dquat& previous, const glm::dquat& q, const glm::dquat& next);

// Squad from q1 to q2 with control points s1, s2 (from squadControl) at u in [0, 1]; q2 and s2
// are flipped together when q2 lies in the other hemisphere, so the shortest arc is taken.
// Equal ends give that orientation throughout (a hold does not wobble towards its neighbours).
glm::dquat squad(const glm::dquat& q1, glm::dquat q2, const glm::dquat& s1, glm::dquat s2,
                 double u);

} // namespace cliphud
