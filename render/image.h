#pragma once
// An 8-bit RGBA picture in memory, rows top to bottom (the PNG order, not GL's).

#include <cstdint>
#include <vector>

namespace cliphud {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; // width * height * 4

    const std::uint8_t* at(int x, int y) const {
        return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    }
};

} // namespace cliphud
