#pragma once
// `cliphud bench frame`: the whole frame, every pass, on the road scenes along their drives: the
// wet road by day (the built-in drive) and the wet road at night (its own animated camera), at
// the sizes, tracked-object counts and MSAA levels asked for; and scene files (a street from
// scripts/make_street) along their animated camera, or from their framed view held still.
//
// Per configuration (FrameBenchRow), over `frames` frames of the drive after the warm-up (on a
// GPU, half a second of drawing first, then the timed frames back to back, as `bench ssr`):
//  * frameMs: the median over frames of the sum of the frame's pass times, on the pass timer's
//    clock (GPU timer queries on a GPU; glFinish + the CPU's steady clock on llvmpipe, where
//    it is the whole frame's time);
//  * cpuMs: the median CPU time of the main thread for the frame (the scene clock, tracked
//    objects, the HUD's layout and the recording of every pass): what the CPU spends while the
//    GPU draws;
//  * passMs: each pass's median, in the order the passes ran;
//  * tracked: the tracked objects of the frame (those of a generated tracks file, written to
//    the output folder as tracks_N.json, and the scene's own);
//  * targetBytes: render-target memory the frame holds; triangles: what the camera view drew.

#include "render/settings.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace cliphud {

struct FrameBenchConfig {
    std::string scene; // "day", "night" or a scene file (named by its stem)
    int width = 1920;
    int height = 1080;
    int objects = 0; // generated tracked objects
    int msaa = 1;
    std::string name() const; // "day 1920x1080, 1000 objects, msaa 4"
};

struct FrameBenchRow {
    FrameBenchConfig config;
    double frameMs = 0.0;
    double cpuMs = 0.0;
    std::size_t tracked = 0;
    std::size_t targetBytes = 0;
    long triangles = 0; // the camera view's triangles in the last timed frame
    std::vector<std::pair<std::string, double>> passMs;
    double passesMatching(bool (*which)(const std::string& pass)) const;
};

// The SSR passes (hiz-build, ssr-*) and the HUD's GPU passes (overlay-occlusion, overlay).
bool ssrPass(const std::string& pass);
bool hudPass(const std::string& pass);

// The grid of every scene x size x object count x MSAA level given.
std::vector<FrameBenchConfig> frameBenchGrid(const std::vector<std::string>& scenes,
                                             const std::vector<std::pair<int, int>>& sizes,
                                             const std::vector<int>& objects,
                                             const std::vector<int>& msaa);

// A tracks file of `count` objects spread over the road (cars as boxes, every tenth a waypoint
// point), as JSON text.
std::string benchTracksJson(int count);

class FrameBench {
public:
    // base: settings every row starts from (--set); tracksDir: where tracks_N.json are written.
    FrameBench(int frames, const Settings& base, std::string tracksDir);
    ~FrameBench();
    FrameBench(const FrameBench&) = delete;
    FrameBench& operator=(const FrameBench&) = delete;

    FrameBenchRow run(const FrameBenchConfig& config);
    std::string device() const;
    const std::string& clock() const { return mClock; }
    int timedFrames() const;

    struct State;

private:
    std::unique_ptr<State> mState;
    std::string mClock;
};

} // namespace cliphud
