#pragma once
// `--stats FILE.json`: the settings the run started with (every row of the settings table), and
// per frame the passes that ran or were culled (and why), their times with the clock that
// measured them, the render targets alive with their memory, and the settings that changed
// since the frame before (camera-path events).

#include "render/frame_stats.h"
#include "render/settings.h"

#include <filesystem>
#include <string>
#include <vector>

namespace cliphud {

class StatsFile {
public:
    StatsFile(std::filesystem::path path, std::string device);
    // settings: as they were for this frame.
    void add(const FrameStats& frame, const Settings& settings);
    // Writes the whole document (atomically: FILE.partial, then renamed). Throws OutputError.
    void write() const;

private:
    std::filesystem::path mPath;
    std::string mDevice;
    std::vector<FrameStats> mFrames;
    std::vector<std::vector<double>> mSettings; // per frame, every row's number()
};

} // namespace cliphud
