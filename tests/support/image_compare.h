#pragma once
// Golden-image comparison for render tests: per-channel differences between two pictures of the
// same size, and a diff image (grey copy of the expected picture, differences in red).

#include "render/image.h"

#include <string>

namespace cliphud::test {

struct ImageDifference {
    bool sameSize = false;
    int maxChannel = 0;        // largest |a - b| over every channel of every pixel (0..255)
    double meanChannel = 0.0;  // mean |a - b| over every RGB channel
    double fractionOver = 0.0; // fraction of pixels whose max channel difference exceeds 8
};

ImageDifference compareImages(const Image& expected, const Image& actual);
Image diffImage(const Image& expected, const Image& actual);

// Non-blank: many distinct colours and real contrast, so a cleared or single-colour frame fails.
struct ImageVariety {
    int distinctColours = 0;
    double lumaStdDev = 0.0;
};
ImageVariety measureVariety(const Image& image);

} // namespace cliphud::test
