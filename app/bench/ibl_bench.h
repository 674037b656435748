#pragma once
// `cliphud bench ibl`: what the image-based lighting's prefilter knobs (specular samples, face
// size, mip count, SH9 or map irradiance) cost in time and memory, and what they buy in accuracy
// against a brute-force Monte Carlo reference of the same environment (shaders/ibl_reference.comp).
//
// Environments: "sun", an equirect made in code with a high dynamic range and sharp features (a
// small disc of 4000 over a sky of about 1, a window-like checker of 40 and 0.05, a dark ground),
// and "sky", the built-in sky gradient. Each is made into its unfiltered source cube once (at
// the largest face the sweep asks for); the reference integrates that cube's mip 0 only.
//
// Per row (IblBenchRow), at 6 * evalSize^2 directions (the texel centres of a small cube):
//  * specular error at roughness 0 and (j - 0.5) / (levels - 1), j = 1..levels-1, looked up the way
//    environment.glsl does (lod roughness * (mips - 1)), in luminance: log RMSE (the RMS of
//    ln((c + e) / (r + e)), e a thousandth of the mean, so dark texels do not dominate) per
//    level and over all, and the largest relative error |c - r| / (r + e);
//  * irradiance / pi error, the same measures;
//  * medianMs: the whole prefilter (source, radiance mips, irradiance) on the pass timer's
//    clock (GPU timer queries, or glFinish + steady clock on llvmpipe), median over `runs`;
//  * bytes: the GPU memory of the prefiltered textures.
// The reference's own noise is measured too: it is the mean of two halves with different sample
// offsets, and half their log RMSE difference is reported (referenceNoise).

#include "render/environment/environment_request.h"

#include <memory>
#include <string>
#include <vector>

namespace cliphud {

struct IblBenchConfig {
    std::string environment; // "sun" or "sky"
    PrefilterKnobs knobs;
    std::string name() const; // "sun: 64 samples, face 128, 6 mips, sh"
};

// The sweep, for each environment: samples 8..512 at face 128 and 6 mips, faces 64 and 256, mips
// 4, 5 and 8, and the irradiance map at 64 and 256 samples.
std::vector<IblBenchConfig> iblBenchGrid();

struct IblBenchRow {
    IblBenchConfig config;
    double medianMs = 0.0;
    std::size_t bytes = 0;
    std::vector<double> specularLogRmse; // per roughness level
    double specularLogRmseAll = 0.0;
    double specularMaxRel = 0.0;
    double irradianceLogRmse = 0.0;
    double irradianceMaxRel = 0.0;
    bool pareto = false; // on its environment's time / specular error front
};

struct IblBenchSetup {
    int evalSize = 16;            // directions: 6 * evalSize^2
    int roughnessLevels = 9;      // specular error measured at roughness(level)
    int referenceSamples = 65536; // per direction and quantity
    int runs = 5;                 // timed prefilters per row (after one warm-up)
};

class IblBench {
public:
    explicit IblBench(const IblBenchSetup& setup);
    ~IblBench();
    IblBench(const IblBench&) = delete;
    IblBench& operator=(const IblBench&) = delete;

    IblBenchRow run(const IblBenchConfig& config);
    std::string device() const;
    const std::string& clock() const { return mClock; }
    const IblBenchSetup& setup() const { return mSetup; }
    // 0 (the mirror), then halfway between the 1 / (levels - 1) steps: 0.0625 .. 0.9375 for 9.
    double roughness(int level) const {
        return level == 0 ? 0.0 : (level - 0.5) / (mSetup.roughnessLevels - 1);
    }
    // Half the log RMSE between the reference's two halves, for an environment run() has used.
    double referenceNoise(const std::string& environment) const;
    double referenceMs(const std::string& environment) const; // its time, same clock

    struct State;

private:
    IblBenchSetup mSetup;
    std::unique_ptr<State> mState;
    std::string mClock;
};

// The generated "sun" environment, width x width / 2.
FloatImage iblBenchSunImage(int width);

} // namespace cliphud
