#pragma once
// What the benches do before timing frames on a GPU: draw for half a second (and at least
// `minimum` frames) so the card reaches the clock a continuously drawing viewer keeps it at.
// Its clock follows its load within a tenth of a second (an H200 was seen falling from 1980 to
// 345 MHz while the CPU computed metrics between frames), so the timed frames that follow are
// drawn back to back too. draw(f) draws frame f of a path `frames` long.

#include <chrono>

namespace cliphud {

template <class Draw> void warmUpGpu(int frames, int minimum, Draw draw) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    for (int f = 0; std::chrono::steady_clock::now() < until || f < minimum; ++f) {
        draw(f % frames);
    }
}

} // namespace cliphud
