#pragma once
// One environment after prefiltering: the textures every lookup reads (environment.glsl), made
// once by EnvironmentPrefilter and kept until the environment changes.

#include "render/environment/environment_request.h"
#include "render/gl/cube_texture.h"
#include "render/gl/texture.h"

#include <cstddef>

namespace cliphud {

struct PrefilteredEnvironment {
    // The environment itself with its whole mip chain: what the specular filter samples (by
    // the mip of each sample's solid angle) and the background shows (mip 0).
    gl::CubeTexture source;
    // GGX-prefiltered radiance: knobs.mipCount mips from knobs.faceSize^2, mip m at roughness
    // m / (mipCount - 1).
    gl::CubeTexture radiance;
    // Irradiance / pi: 9 SH coefficients (a 9x1 RGBA32F texture, irradiance=sh) or a cubemap
    // of kIrradianceMapSize^2 (irradiance=map, environment_request.h); the other one is empty.
    gl::Texture irradianceSh;
    gl::CubeTexture irradianceMap;
    PrefilterKnobs knobs;

    explicit operator bool() const { return bool(radiance); }
    std::size_t byteSize() const {
        return source.byteSize() + radiance.byteSize() + irradianceSh.byteSize() +
               irradianceMap.byteSize();
    }
};

} // namespace cliphud
