#pragma once
// `--stats FILE.json`: per frame, the passes that ran or were culled (and why), their times
// with the clock that measured them, and the render targets alive with their memory.

#include "render/frame_stats.h"

#include <filesystem>
#include <string>
#include <vector>

namespace cliphud {

class StatsFile {
public:
    StatsFile(std::filesystem::path path, std::string device);
    void add(const FrameStats& frame);
    // Writes the whole document (atomically: FILE.partial, then renamed). Throws OutputError.
    void write() const;

private:
    std::filesystem::path mPath;
    std::string mDevice;
    std::vector<FrameStats> mFrames;
};

} // namespace cliphud
