#pragma once
// `--range A:B` of `cliphud render`: frames A to B-1 of a run, so a long path can be split over
// many machines and the parts put side by side (each writes the same frame_NNNNN.png names the
// whole run would). "A:" runs to the run's end. Problems are UsageError, one line, naming
// --range.

#include <optional>
#include <string>

namespace cliphud {

struct FrameRange {
    int first = 0;
    std::optional<int> end; // one past the last frame; none: to the end of the run
};

FrameRange parseFrameRange(const std::string& text);

// The range within a run of `frames` frames: end clamped to it (the last part of a split into
// equal parts may reach past the end). A first frame at or past the end is a UsageError.
FrameRange clampFrameRange(const FrameRange& range, int frames);

} // namespace cliphud
