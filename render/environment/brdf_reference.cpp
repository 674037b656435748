#include "render/environment/brdf_reference.h"

#include <algorithm>
#include <cmath>

namespace cliphud {

glm::dvec2 brdfScaleBias(double nDotV, double roughness, int steps) {
    const double pi = 3.14159265358979323846;
    const double alpha = roughness * roughness;
    const double a2 = alpha * alpha;
    const glm::dvec3 v(std::sqrt(std::max(0.0, 1.0 - nDotV * nDotV)), 0.0, nDotV);
    const int phiSteps = std::max(1, steps / 2);
    const double dMu = 1.0 / double(steps);
    const double dPhi = pi / double(phiSteps);
    double a = 0.0;
    double b = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double nDotL = (double(i) + 0.5) * dMu;
        const double sinL = std::sqrt(std::max(0.0, 1.0 - nDotL * nDotL));
        // Smith visibility depends on nDotL only: once per ring.
        const double gv = nDotL * std::sqrt(nDotV * nDotV * (1.0 - a2) + a2);
        const double gl = nDotV * std::sqrt(nDotL * nDotL * (1.0 - a2) + a2);
        const double vis = 0.5 / std::max(gv + gl, 1e-300);
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = (double(j) + 0.5) * dPhi;
            const glm::dvec3 l(sinL * std::cos(phi), sinL * std::sin(phi), nDotL);
            const glm::dvec3 h = glm::normalize(l + v);
            const double nDotH = h.z;
            const double d = nDotH * nDotH * (a2 - 1.0) + 1.0;
            const double ggx = a2 / (pi * d * d);
            const double fc = std::pow(1.0 - std::max(0.0, glm::dot(v, h)), 5.0);
            // d(omega) = d(cos theta) d(phi); twice, for the mirrored half.
            const double f = ggx * vis * nDotL * dMu * dPhi * 2.0;
            a += (1.0 - fc) * f;
            b += fc * f;
        }
    }
    return glm::dvec2(a, b);
}

} // namespace cliphud
