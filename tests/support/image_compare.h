#pragma once
// Golden-image comparison for render tests: per-channel differences between two pictures of the
// same size, a diff image (grey copy of the expected picture, differences in red), and the one
// golden check every render test makes.

#include "render/image.h"

#include <filesystem>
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

// The golden tolerance: the same renderer on another Mesa build rounds and rasterises edges a
// little differently, so a mean channel difference of 0.5, 0.5% of pixels off by more than 8 and
// single pixels off by up to 96 pass; a real change (exposure doubled, a material lost) does not.
bool withinGoldenTolerance(const ImageDifference& d);

// `actual` against the PNG at `golden` within that tolerance. On failure, `stem`_actual.png and
// `stem`_diff.png are written to the test output folder and the failure names them.
// CLIPHUD_UPDATE_GOLDEN=1 rewrites the golden instead (and skips), after a person has looked.
void expectMatchesGolden(const std::filesystem::path& golden, const Image& actual,
                         const std::string& stem);

// Non-blank: many distinct colours and real contrast, so a cleared or single-colour frame fails.
struct ImageVariety {
    int distinctColours = 0;
    double lumaStdDev = 0.0;
};
ImageVariety measureVariety(const Image& image);

} // namespace cliphud::test
