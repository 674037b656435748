#pragma once
// The camera path the viewer plays and records: the path being edited, the file it came from
// and saves to, and its playback (rebuilt after every edit, keeping the clock). Record mode adds
// keys from the current camera; editing a key's time keeps the keys in time order.

#include "render/path/path_playback.h"
#include "render/settings.h"

#include <optional>
#include <string>

namespace cliphud {

class PathSession {
public:
    const CameraPath& path() const { return mPath; }
    bool empty() const { return mPath.keys.empty(); }
    PathPlayback* playback() { return mPlayback ? &*mPlayback : nullptr; }

    // Replaces the path (events of the old one are undone on `settings` first).
    void set(CameraPath path, std::string file, Settings& settings);
    const std::string& file() const { return mFile; }
    void setFile(std::string file) { mFile = std::move(file); }

    // A key from `camera` at the current playback time, or one second after the last key when
    // that time already has one; returns its index.
    std::size_t addKey(const Camera& camera, Settings& settings);
    void removeKey(std::size_t index, Settings& settings);
    // Moves key `index` to time t (kept in order); returns its new index.
    std::size_t setKeyTime(std::size_t index, double t, Settings& settings);
    void setLoop(bool loop, Settings& settings);

    // Advances the clock (when playing), applies due events, and returns the camera.
    Camera update(double seconds, Settings& settings, const Camera& lens);

private:
    void rebuild(Settings& settings);

    CameraPath mPath;
    std::string mFile;
    std::optional<PathPlayback> mPlayback;
};

} // namespace cliphud
