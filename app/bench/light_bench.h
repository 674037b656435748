#pragma once
// `cliphud bench lights`: what a frame costs against the number of lamps along a street at night
// (render/scene/lamp_road.h: 16 to 4,096 spot and point lights and the sun), with clustered
// light culling (the light-cull pass) and with the plain loop over every light in every pixel,
// which is the reference: the clustered image must equal it (the culling is conservative).
//
// Per lamp count and mode (LightBenchRow), over `frames` frames of a drive along the road
// (after `warmup` frames: shader compilation, the first cluster sizing):
//  * frameMs: the median over frames of the sum of the frame's pass times, on the pass timer's
//    clock (GPU timer queries on a GPU, glFinish + the CPU's steady clock on llvmpipe);
//    forwardMs and cullMs: the medians of the forward and light-cull passes;
//  * lightBytes: the light buffer; clusterBytes: the cluster grid and index list;
//  * against the plain loop's image of the last frame, the clustered one's largest
//    difference in HDR colour relative to the brightest plain pixel, and its PSNR on the
//    8-bit output (kPsnrIdentical when equal).
// On a GPU, the timed frames are drawn back to back after half a second of drawing, so the card
// holds the clock a viewer keeps it at (see ssr_bench.cpp).

#include <memory>
#include <string>
#include <vector>

namespace cliphud {

struct LightBenchRow {
    int lamps = 0;
    bool clustered = false;
    bool cullRan = false; // the plan ran light-cull (false for the plain rows)
    double frameMs = 0.0;
    double forwardMs = 0.0;
    double cullMs = 0.0;
    std::size_t lightBytes = 0;
    std::size_t clusterBytes = 0;
    double maxRelativeDifference = 0.0; // clustered rows: against the plain loop
    double psnr = 0.0;
};

class LightBench {
public:
    LightBench(int width, int height, int frames);
    ~LightBench();
    LightBench(const LightBench&) = delete;
    LightBench& operator=(const LightBench&) = delete;

    // The clustered row then the plain row for this many lamps.
    std::vector<LightBenchRow> run(int lamps);
    // Also write each lamp count's last clustered frame to dir/lights_N.png.
    void writeImagesTo(const std::string& dir);
    std::string device() const;
    const std::string& clock() const { return mClock; }
    int width() const;
    int height() const;
    int timedFrames() const;

    struct State;

private:
    std::unique_ptr<State> mState;
    std::string mClock;
};

} // namespace cliphud
