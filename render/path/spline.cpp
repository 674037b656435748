#include "render/path/spline.h"

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

double magnitude(const glm::dvec3& p) {
    return std::max({1.0, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

// log and exp of unit quaternions, as pure quaternions (w = 0) held in a dvec3.
glm::dvec3 logUnit(const glm::dquat& q) {
    glm::dvec3 v(q.x, q.y, q.z);
    double s = glm::length(v);
    if (s < 1e-12) {
        return v; // sin(a) ~ a near the identity
    }
    double angle = std::atan2(s, q.w);
    return v * (angle / s);
}

glm::dquat expPure(const glm::dvec3& v) {
    double a = glm::length(v);
    if (a < 1e-12) {
        return glm::normalize(glm::dquat(1.0, v.x, v.y, v.z));
    }
    glm::dvec3 axis = v * (std::sin(a) / a);
    return glm::dquat(std::cos(a), axis.x, axis.y, axis.z);
}

glm::dquat sameHemisphere(const glm::dquat& reference, const glm::dquat& q) {
    return glm::dot(reference, q) < 0.0 ? -q : q;
}

} // namespace

bool samePoint(const glm::dvec3& a, const glm::dvec3& b) {
    double scale = std::max(magnitude(a), magnitude(b));
    return glm::length(b - a) <= 1e-12 * scale;
}

glm::dvec3 centripetalCatmullRom(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                                 const glm::dvec3& p3, double u) {
    // Relative to p1: the differences are exact in double even at 1e7 m. Each knot interval
    // comes from its own pair of neighbours: p3 - p2 taken as (p3 - p1) - (p2 - p1) cancels to
    // zero when one key is many orders of magnitude farther out than the others (then d2 = 0
    // and the tangent is NaN; found by fuzz_path_file with a key at 1e33 m).
    glm::dvec3 d = p2 - p1;
    if (samePoint(p1, p2)) {
        return p1;
    }
    glm::dvec3 a = samePoint(p0, p1) ? -d : p0 - p1; // p0 - p1
    glm::dvec3 e = samePoint(p3, p2) ? d : p3 - p2;  // p3 - p2
    glm::dvec3 c = d + e;                            // p3 - p1
    double d0 = std::sqrt(glm::length(a));
    double d1 = std::sqrt(glm::length(d));
    double d2 = std::sqrt(glm::length(e));
    // Tangents of the non-uniform Catmull-Rom with knot intervals d0, d1, d2, scaled to the
    // segment's own parameter.
    glm::dvec3 m1 = (-a / d0 - (d - a) / (d0 + d1) + d / d1) * d1;
    glm::dvec3 m2 = (d / d1 - c / (d1 + d2) + e / d2) * d1;
    u = std::clamp(u, 0.0, 1.0);
    double u2 = u * u;
    double u3 = u2 * u;
    double h10 = u3 - 2.0 * u2 + u;
    double h01 = -2.0 * u3 + 3.0 * u2;
    double h11 = u3 - u2;
    return p1 + (h10 * m1 + h01 * d + h11 * m2);
}

glm::dquat slerpShortest(const glm::dquat& a, glm::dquat b, double u) {
    if (u <= 0.0) {
        return a;
    }
    double cosine = glm::dot(a, b);
    if (cosine < 0.0) {
        b = -b;
        cosine = -cosine;
    }
    if (u >= 1.0) {
        return b;
    }
    if (cosine > 1.0 - 1e-9) {
        return glm::normalize(a * (1.0 - u) + b * u);
    }
    double angle = std::acos(std::min(cosine, 1.0));
    double s = std::sin(angle);
    return glm::normalize(a * (std::sin((1.0 - u) * angle) / s) + b * (std::sin(u * angle) / s));
}

glm::dquat squadControl(const glm::dquat& previous, const glm::dquat& q, const glm::dquat& next) {
    glm::dquat inverse = glm::conjugate(q);
    glm::dvec3 toNext = logUnit(inverse * sameHemisphere(q, next));
    glm::dvec3 toPrevious = logUnit(inverse * sameHemisphere(q, previous));
    return glm::normalize(q * expPure(-(toNext + toPrevious) * 0.25));
}

glm::dquat squad(const glm::dquat& q1, glm::dquat q2, const glm::dquat& s1, glm::dquat s2,
                 double u) {
    if (glm::dot(q1, q2) < 0.0) {
        q2 = -q2;
        s2 = -s2;
    }
    if (glm::dot(q1, q2) > 1.0 - 1e-15) {
        return q1; // the same orientation at both ends holds still, whatever the neighbours
    }
    u = std::clamp(u, 0.0, 1.0);
    glm::dquat outer = slerpShortest(q1, q2, u);
    glm::dquat inner = slerpShortest(s1, s2, u);
    return slerpShortest(outer, inner, 2.0 * u * (1.0 - u));
}

} // namespace cliphud
