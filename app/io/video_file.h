#pragma once
// Numbered PNG frames to a video through the ffmpeg program, when it is installed (cliphud
// links no codec library). H.264 in yuv420p, which every player opens; odd sizes are padded
// by one pixel because yuv420p needs even ones.

#include <filesystem>
#include <string>

namespace cliphud {

// The ffmpeg found on PATH, or empty.
std::string findFfmpeg();

// Encodes folder/frame_%05d.png at `fps` into `video` (through NAME.partial.EXT, renamed when
// ffmpeg succeeds). Throws OutputError with ffmpeg's last error line on failure.
void encodeVideo(const std::string& ffmpeg, const std::filesystem::path& folder, int fps,
                 const std::filesystem::path& video);

} // namespace cliphud
