#pragma once
// A linear floating-point RGB picture in memory, rows top to bottom: an environment's
// equirectangular image (longitude across, +Y at the top row), as app/io/hdr_file reads it or a
// test writes it. Plain data, no GL.

#include <cstddef>
#include <string>
#include <vector>

namespace cliphud {

struct FloatImage {
    std::string name; // where it came from (a file name), for reasons and messages
    int width = 0;
    int height = 0;
    std::vector<float> rgb; // width * height * 3, linear radiance

    float* at(int x, int y) {
        return rgb.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
    }
    const float* at(int x, int y) const {
        return rgb.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
    }
};

} // namespace cliphud
