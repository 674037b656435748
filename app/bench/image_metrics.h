#pragma once
// How far a rendered image is from a reference, on a chosen set of pixels: what `cliphud bench
// ssr` reports for each reflection method against the planar reference.
//
// Contract: both images have the same size and the mask has one byte per pixel (non-zero: the
// pixel counts), rows top to bottom like Image. Errors are in 8-bit display values of R, G, B.
//  * psnr: 10 log10(255^2 / MSE) over the masked pixels' channels; kPsnrIdentical when the
//    images agree there exactly; 0 when the mask is empty (the caller reports "no pixels").
//  * ssim: Wang et al. 2004 on luma (Rec. 709 weights), 7x7 box windows clamped at the image
//    border, C1 = (0.01 * 255)^2, C2 = (0.03 * 255)^2; the mean of the SSIM map over the masked
//    pixels (1 = identical); 0 when the mask is empty. Windows see unmasked neighbours too: the
//    structure around a reflection is part of how it looks.
//  * meanAbsError: mean over masked pixels of the mean |difference| of R, G, B.

#include "render/image.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cliphud {

constexpr double kPsnrIdentical = 100.0;

struct PixelMask {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> on; // width * height

    PixelMask() = default;
    PixelMask(int w, int h) : width(w), height(h), on(std::size_t(w) * std::size_t(h), 0) {}
    std::size_t count() const;
};

double psnr(const Image& result, const Image& reference, const PixelMask& mask);
double ssim(const Image& result, const Image& reference, const PixelMask& mask);
double meanAbsError(const Image& result, const Image& reference, const PixelMask& mask);

} // namespace cliphud
