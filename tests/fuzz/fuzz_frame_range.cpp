// Fuzz target: `cliphud render --range FIRST:END` through parseFrameRange and clampFrameRange.
// A rejected text must give one line of UsageError; an accepted one must be a non-empty range
// of frame numbers, and clamped to a run of 1 to 1000 frames it must lie inside that run.

#include "app/cli/frame_range.h"
#include "app/exit_codes.h"
#include "tests/fuzz/fuzz_check.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    // The first byte picks the run's length; the rest is the option's text.
    const int frames = 1 + int(data[0]) * 4;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    cliphud::FrameRange range;
    try {
        range = cliphud::parseFrameRange(text);
    } catch (const cliphud::UsageError& e) {
        cliphud::fuzz::requireOneLine(e.what());
        return 0;
    }
    if (range.first < 0 || (range.end && *range.end <= range.first)) {
        std::fprintf(stderr, "fuzz: accepted '%s' as %d:%d\n", text.c_str(), range.first,
                     range.end ? *range.end : -1);
        std::abort();
    }
    try {
        const cliphud::FrameRange clamped = cliphud::clampFrameRange(range, frames);
        if (!clamped.end || clamped.first < 0 || *clamped.end > frames ||
            *clamped.end <= clamped.first) {
            std::fprintf(stderr, "fuzz: clamped '%s' to %d:%d in a run of %d\n", text.c_str(),
                         clamped.first, clamped.end ? *clamped.end : -1, frames);
            std::abort();
        }
    } catch (const cliphud::UsageError& e) {
        cliphud::fuzz::requireOneLine(e.what());
    }
    return 0;
}
