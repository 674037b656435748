#pragma once
// What environment a frame lights with, and with which prefilter knobs: the options, the scene's
// sky colours and the --env image reduced to one comparable value. Two frames with equal
// requests share one prefiltered environment; a different one is filtered again, once. Rotation
// and intensity are applied at lookup, so they are not part of it. No GL.

#include "render/float_image.h"
#include "render/options.h"
#include "render/scene/scene.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>

namespace cliphud {

// The knobs of one prefilter, as the settings give them or a benchmark sweeps them.
struct PrefilterKnobs {
    int faceSize = 128;        // specular cubemap mip 0, texels per side
    int mipCount = 6;          // specular mips, roughness = mip / (mipCount - 1)
    int specularSamples = 256; // GGX importance samples per texel (mips 1 and up)
    IrradianceMethod irradiance = IrradianceMethod::Map;
    bool operator==(const PrefilterKnobs& o) const {
        return faceSize == o.faceSize && mipCount == o.mipCount &&
               specularSamples == o.specularSamples && irradiance == o.irradiance;
    }
};

// Texels per side of the irradiance cubemap of env.irradiance=map.
constexpr int kIrradianceMapSize = 32;

// "6x128^2, 6 mips, 64 samples, SH9 irradiance": what a prefilter with these knobs makes.
std::string describePrefilter(const PrefilterKnobs& knobs);

// The knobs of `options`, made consistent: faceSize a power of two in 8..1024, mipCount in
// 1..log2(faceSize) + 1.
PrefilterKnobs prefilterKnobs(const EnvironmentOptions& options);

struct EnvironmentRequest {
    // Sky, File or None; File only with an image (env.source=file without one is None).
    EnvironmentSource source = EnvironmentSource::None;
    std::shared_ptr<const FloatImage> file; // source File: the image (kept alive while used)
    glm::vec3 skyZenith{0.0f};              // source Sky: the gradient's colours
    glm::vec3 skyHorizon{0.0f};
    PrefilterKnobs knobs;
    // Why there is no environment, for the plan ("env.source=none"); empty otherwise.
    std::string noneReason;

    bool present() const { return source != EnvironmentSource::None; }
    // Same source and knobs: the prefiltered textures of one serve the other.
    bool sameAs(const EnvironmentRequest& other) const;
    // "'sky'" or "'studio.hdr'", for reasons.
    std::string name() const;
};

// The environment `options` ask for in `scene`, with `file` the --env image (may be null).
EnvironmentRequest environmentRequest(const EnvironmentOptions& options, const Scene& scene,
                                      std::shared_ptr<const FloatImage> file);

} // namespace cliphud
