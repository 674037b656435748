#pragma once
// `cliphud bench ssr`: every reflection method over a grid of steps, stride and thickness on the
// built-in road scene, driven along a camera path, against the exact planar reference.
//
// Per configuration (SsrBenchRow):
//  * medianMs: median over the timed frames of the SSR passes' time (hiz-build, ssr-*, and for
//    planar its second scene render), on the clock the driver makes meaningful (GPU timer
//    queries; glFinish + CPU clock on llvmpipe): see clock().
//  * psnr, ssim, meanError: the displayed image against the planar reference's, over reflective
//    pixels on the mirror plane (where the reference is exact): roughness below the cut-off,
//    non-zero reflection weight, within 2 cm of the plane.
//  * psnrOnScreen: the same over the reflective pixels whose reflected object is visible on
//    screen (the mirrored hit, projected into the camera, lands in the viewport unoccluded):
//    the pixels a screen-space method can get right at all.
//  * psnrHits: the same over those of them where the trace hit with full confidence (no edge or
//    facing fade, no sky fallback): how right the colour is where the method claims a hit, so
//    misses and fades (psnrOnScreen) can be told apart from wrong hits.
//  * coverage: of the reflective pixels where the reference reflects an object (not sky), the
//    share where the method's trace reports a hit (confidence > 0).
//  * passMs: the median of each of those passes on its own.
//  * stillFlicker: the camera held at the first timed frame's pose for kStillFrames frames; the
//    99th percentile over reflective pixels of each pixel's standard deviation (colour 0..1):
//    see temporal_metrics.h. 0 for a method without temporal noise or feedback.
//  * driveChange, driveChangeP99: along the drive, the change of the reflective pixels from one
//    frame to the next after following each back through its depth (temporal_metrics.h); the
//    median over frame pairs of the mean and of the 99th percentile. The planar row's are the
//    exact reflection's own: a mirror's content moves even when it is right.
//  * fetches: depth-buffer reads per reflective pixel (the trace's step count: one read per
//    step, plus the refinement's 8 and Hi-Z's extra read per finest-level candidate).
// Reference images and masks are rendered once per path frame and shared by all rows.

#include "render/camera.h"
#include "render/image.h"
#include "render/settings.h"

#include "app/bench/image_metrics.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace cliphud {

struct SsrBenchConfig {
    std::string name;
    SsrMethod method = SsrMethod::HiZ;
    std::string variant; // "", "half", "fragment", "previous", "previous+reprojection"
    int steps = 64;
    float stepSize = 0.5f;
    float stride = 2.0f;
    float thickness = 0.6f;
    std::vector<std::string> settings() const; // key=value for Settings::assign
};

constexpr int kStillFrames = 32;

// The full grid (about 70 rows).
std::vector<SsrBenchConfig> ssrBenchGrid();

struct SsrBenchRow {
    SsrBenchConfig config;
    double medianMs = 0.0;
    double psnr = 0.0;
    double psnrOnScreen = 0.0;
    double psnrHits = 0.0;
    double ssim = 0.0;
    double meanError = 0.0;
    double coverage = 0.0;
    double fetches = 0.0;
    double stillFlicker = 0.0;
    double driveChange = 0.0;
    double driveChangeP99 = 0.0;
    bool pareto = false; // on the time / psnrOnScreen front
    // medianMs split by pass, in the order they ran: where the time goes.
    std::vector<std::pair<std::string, double>> passMs;
};

// Where the bench camera is at frame `frame` of the drive (30 frames per second).
Camera ssrBenchCamera(const Scene& scene, int frame);

class SsrBench {
public:
    // base: settings every row starts from (--set), before the row's own.
    SsrBench(int width, int height, int frames, const Settings& base);
    ~SsrBench();
    SsrBench(const SsrBench&) = delete;
    SsrBench& operator=(const SsrBench&) = delete;

    SsrBenchRow run(const SsrBenchConfig& config);
    // Also write each row's last frame (result, reference, error) as PNGs into dir.
    void writeImagesTo(const std::string& dir);

    std::string device() const;
    const std::string& clock() const { return mClock; }
    int timedFrames() const;
    double reflectivePixelsPerFrame() const; // mean mask sizes, for the report
    double onScreenPixelsPerFrame() const;

    struct State; // the context, scene and per-frame references

private:
    std::unique_ptr<State> mState;
    std::string mClock;
};

} // namespace cliphud
