#pragma once
// `cliphud bench shadows`: what the sun's cascaded shadow maps cost in time and memory against
// how far they are from exact shadows, on the dry road scene driven along the bench path.
//
// Reference: per frame and pixel, the camera ray's nearest surface and 64 stratified rays from it
// to the sun's disc (0.267 degrees in radius, so its penumbra is in the reference) against every
// triangle of the scene (render/raycast/shadow_reference.h, on the CPU), so the reference shares
// no code with the shadow maps it judges.
// The shadow maps' answer is what the user sees: the frame's HDR colour with shadows over the
// same frame without them, with the environment and SSR off so the sun is the only light; that
// ratio is the shadow factor at every pixel the sun reaches at all.
//
// Per configuration (ShadowBenchRow), over the pixels where both answers exist:
//  * meanError: mean |factor - reference| (0 exact; an edge softer or harder than the sun's
//    own penumbra counts against it);
//  * wrongShare: the share of pixels where they disagree by more than a half (acne, holes,
//    light leaks, peter-panning, blocky edges);
//  * medianMs: the shadow passes' time, median over the timed frames, on the pass timer's clock
//    (GPU timer queries; glFinish + CPU clock on llvmpipe), back to back on a GPU as bench ssr;
//  * forwardMs: the forward pass's, where the shadow lookups and their filter are paid; the
//    Pareto front is over the sum of the two;
//  * bytes: the shadow maps' memory.

#include "render/settings.h"

#include <memory>
#include <string>
#include <vector>

namespace cliphud {

struct ShadowBenchConfig {
    int mapSize = 2048;
    int cascades = 3;
    int filter = 3;
    std::string name() const;                  // "2048 px, 3 cascades, filter 3"
    std::vector<std::string> settings() const; // key=value for Settings::assign
};

// Map sizes 512..4096 x cascades 1..4 x filters 1, 3, 5 (filter 1: one
// hardware-compared tap).
std::vector<ShadowBenchConfig> shadowBenchGrid();

struct ShadowBenchRow {
    ShadowBenchConfig config;
    double meanError = 0.0;
    double wrongShare = 0.0;
    double medianMs = 0.0;  // shadow passes
    double forwardMs = 0.0; // the forward pass, lookups and filter included
    std::size_t bytes = 0;
    bool pareto = false; // on the (shadow + forward time) / mean error front
};

class ShadowBench {
public:
    // base: what every row starts from (--set), before the row's own settings.
    ShadowBench(int width, int height, int frames, const Settings& base);
    ~ShadowBench();
    ShadowBench(const ShadowBench&) = delete;
    ShadowBench& operator=(const ShadowBench&) = delete;

    ShadowBenchRow run(const ShadowBenchConfig& config);
    std::string device() const;
    const std::string& clock() const { return mClock; }
    double referenceSeconds() const; // CPU time of all the references made so far
    double comparedPixels() const;   // per frame, mean: the pixels the errors are over

    struct State;

private:
    std::unique_ptr<State> mState;
    std::string mClock;
};

} // namespace cliphud
