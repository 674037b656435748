#include "app/cli/frame_range.h"

#include "app/exit_codes.h"

#include <algorithm>

namespace cliphud {
namespace {

constexpr int kMaxFrame = 1000000; // as --frames

int frameNumber(const std::string& text, const std::string& whole) {
    const bool digits = !text.empty() && text.size() <= 7 &&
                        text.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stoi(text) > kMaxFrame) {
        throw UsageError("--range: expected FIRST:END, frame numbers from 0 to " +
                         std::to_string(kMaxFrame) + " (END may be left out), got '" + whole + "'");
    }
    return std::stoi(text);
}

} // namespace

FrameRange parseFrameRange(const std::string& text) {
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) {
        throw UsageError("--range: expected FIRST:END (frames FIRST to END-1, or FIRST: to the "
                         "end), got '" +
                         text + "'");
    }
    FrameRange range;
    range.first = frameNumber(text.substr(0, colon), text);
    const std::string end = text.substr(colon + 1);
    if (!end.empty()) {
        range.end = frameNumber(end, text);
        if (*range.end <= range.first) {
            throw UsageError("--range " + text +
                             ": END must be after FIRST (frames FIRST to "
                             "END-1)");
        }
    }
    return range;
}

FrameRange clampFrameRange(const FrameRange& range, int frames) {
    if (range.first >= frames) {
        throw UsageError("--range: the run has " + std::to_string(frames) + " frame" +
                         (frames == 1 ? "" : "s") + " (0 to " + std::to_string(frames - 1) +
                         "), there is no frame " + std::to_string(range.first));
    }
    FrameRange clamped = range;
    clamped.end = range.end ? std::min(*range.end, frames) : frames;
    return clamped;
}

} // namespace cliphud
