#pragma once
// Environment images from disk: Radiance .hdr (RGBE), decoded by stb_image into a linear float
// RGB image (render/float_image.h) for image-based lighting (`--env FILE.hdr`). Problems with
// the file become BadInputError with a one-line message that starts with the name.
//
// Accepted: an equirectangular panorama, exactly twice as wide as high, from 8x4 to 8192x4096
// texels (the size budget: 8192 x 4096 x 3 floats is 384 MiB decoded), every texel finite and
// not negative. The header is read before anything is decoded, so a small file cannot make us
// allocate what its header claims beyond that budget.

#include "render/float_image.h"

#include <string>
#include <vector>

namespace cliphud {

constexpr int kMaxHdrWidth = 8192;
constexpr std::size_t kMaxHdrFileBytes = std::size_t(256) << 20;

// Decodes the bytes of a .hdr file; `name` starts every error message.
FloatImage decodeHdr(const std::vector<unsigned char>& bytes, const std::string& name);

// Reads and decodes `path` (the image's name is the path).
FloatImage loadHdrFile(const std::string& path);

} // namespace cliphud
