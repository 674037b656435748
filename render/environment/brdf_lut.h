#pragma once
// The split-sum BRDF table (ibl_brdf_lut.comp): RG16F, x = nDotV, y = roughness, texel centres
// at (i + 0.5) / size; (r, g) the scale and bias of F0 and F90. The same for every environment,
// so it is computed once per renderer, on the GPU.

#include "render/gl/texture.h"

namespace cliphud {

constexpr int kBrdfLutSize = 64;
constexpr int kBrdfLutSamples = 1024;

gl::Texture makeBrdfLut(int size = kBrdfLutSize, int samples = kBrdfLutSamples);

} // namespace cliphud
