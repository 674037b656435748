#pragma once
// The split-sum BRDF table's value by brute force on the CPU, in double precision: the scale A
// and bias B with f0 * A + f90 * B the directional albedo of GGX with height-correlated Smith
// visibility (shaders/brdf.glsl) at this nDotV and perceptual roughness (alpha = roughness^2).
// A midpoint quadrature over the light direction, independent of the GPU table's importance
// sampling (ibl_brdf_lut.comp): the reference beside it for tests and `cliphud bench ibl`. No GL.

#include <glm/glm.hpp>

namespace cliphud {

// `steps` cells along cos(theta) and steps / 2 along phi (the integrand is symmetric about the
// plane of n and v). With 2048, within about 1e-3 for roughness 0.2 and above; a sharper lobe
// needs more.
glm::dvec2 brdfScaleBias(double nDotV, double roughness, int steps = 2048);

} // namespace cliphud
