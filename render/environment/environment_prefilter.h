#pragma once
// Prefiltering, in compute shaders (shaders/ibl_*.comp): an environment (the built-in sky or an
// equirectangular image) becomes a mipmapped cubemap, then the GGX radiance mips (filtered
// importance sampling), then diffuse irradiance (SH9 or a small map). Runs when the environment
// changes (the env-prefilter pass), never per frame. A benchmark calls it directly with the knobs
// it sweeps and reads the result back (CubeTexture::readLevel, the SH texture).
//
// Contract: an OpenGL 4.5 context is current for the object's life and every call; the request
// has a source (Sky, or File with an image). Leaves no program, texture or image unit bound.

#include "render/environment/environment_request.h"
#include "render/environment/prefiltered_environment.h"
#include "render/gl/program.h"

namespace cliphud {

// Texels per side of the source cubemap: an image's width / 4 (a face spans a quarter of the
// longitude) as a power of two, 16..1024; the sky's 128, or faceSize if larger.
int environmentSourceSize(const EnvironmentRequest& request);

class EnvironmentPrefilter {
public:
    EnvironmentPrefilter();
    PrefilteredEnvironment prefilter(const EnvironmentRequest& request) const;

private:
    gl::Program mFromSky;
    gl::Program mFromImage;
    gl::Program mSpecular;
    gl::Program mSh;
    gl::Program mIrradianceMap;
};

} // namespace cliphud
