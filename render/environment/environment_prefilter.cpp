#include "render/environment/environment_prefilter.h"

#include "render/passes/compute_dispatch.h"
#include "shaders/environment_interface.h"

#include <algorithm>
#include <string>

namespace cliphud {
namespace {

int log2Floor(int v) {
    int l = 0;
    while ((v >> (l + 1)) > 0) {
        ++l;
    }
    return l;
}

// Dispatches over every texel of a cube level (8x8 groups, one layer per face).
void dispatchCube(int size) {
    glDispatchCompute(GLuint((size + 7) / 8), GLuint((size + 7) / 8), 6);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
}

void bindCubeImage(const gl::CubeTexture& cube, int level, GLenum format) {
    glBindImageTexture(IBL_OUT, cube.name(), level, GL_TRUE, 0, GL_WRITE_ONLY, format);
}

void unbind() {
    glBindTextureUnit(IBL_IN, 0);
    glBindImageTexture(IBL_OUT, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glUseProgram(0);
}

// The image as a 2D float texture that wraps across longitude and clamps at the poles.
gl::TextureHandle uploadEquirect(const FloatImage& image) {
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    glTextureStorage2D(name, 1, GL_RGB32F, image.width, image.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(name, 0, 0, 0, image.width, image.height, GL_RGB, GL_FLOAT,
                        image.rgb.data());
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return gl::TextureHandle(name);
}

} // namespace

int environmentSourceSize(const EnvironmentRequest& request) {
    if (request.source != EnvironmentSource::File || !request.file) {
        return std::max(128, request.knobs.faceSize);
    }
    int size = 16;
    while (size < request.file->width / 4 && size < 1024) {
        size *= 2;
    }
    return size;
}

EnvironmentPrefilter::EnvironmentPrefilter()
    : mFromSky(gl::Program::compute("ibl_source.comp", "#define SKY 1\n")),
      mFromImage(gl::Program::compute("ibl_source.comp")),
      mSpecular(gl::Program::compute("ibl_specular.comp")),
      mSh(gl::Program::compute("ibl_sh.comp")),
      mIrradianceMap(gl::Program::compute("ibl_irradiance.comp")) {}

PrefilteredEnvironment EnvironmentPrefilter::prefilter(const EnvironmentRequest& request) const {
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    PrefilteredEnvironment env;
    // A benchmark may pass any knobs: a power-of-two face, no mip below 1x1.
    PrefilterKnobs k = request.knobs;
    k.faceSize = std::clamp(1 << log2Floor(std::max(1, k.faceSize)), 1, 2048);
    k.mipCount = std::clamp(k.mipCount, 1, log2Floor(k.faceSize) + 1);
    k.specularSamples = std::max(1, k.specularSamples);
    env.knobs = k;
    const int sourceSize = environmentSourceSize(request);
    const int sourceLevels = log2Floor(sourceSize) + 1;

    // 1. The environment into the source cubemap, and its mip chain.
    env.source = gl::CubeTexture(GL_RGBA16F, sourceSize, sourceLevels);
    gl::TextureHandle equirect;
    const gl::Program& from = request.source == EnvironmentSource::File ? mFromImage : mFromSky;
    from.use();
    from.set("uSize", sourceSize);
    if (request.source == EnvironmentSource::File) {
        equirect = uploadEquirect(*request.file);
        glBindTextureUnit(IBL_IN, equirect.get());
    } else {
        from.set("uSkyZenith", request.skyZenith);
        from.set("uSkyHorizon", request.skyHorizon);
    }
    bindCubeImage(env.source, 0, GL_RGBA16F);
    dispatchCube(sourceSize);
    glGenerateTextureMipmap(env.source.name());
    glBindTextureUnit(IBL_IN, 0);
    equirect.reset();

    // 2. The GGX radiance mips.
    env.radiance = gl::CubeTexture(GL_RGBA16F, k.faceSize, k.mipCount);
    mSpecular.use();
    mSpecular.set("uSourceSize", sourceSize);
    mSpecular.set("uSamples", k.specularSamples);
    glBindTextureUnit(IBL_IN, env.source.name());
    for (int mip = 0; mip < k.mipCount; ++mip) {
        const int size = std::max(1, k.faceSize >> mip);
        mSpecular.set("uSize", size);
        mSpecular.set("uRoughness", k.mipCount > 1 ? float(mip) / float(k.mipCount - 1) : 0.0f);
        bindCubeImage(env.radiance, mip, GL_RGBA16F);
        dispatchCube(size);
    }

    // 3. Irradiance, from a coarse level of the source (it is smooth: its detail is wasted).
    if (k.irradiance == IrradianceMethod::Sh) {
        const int lod = std::max(0, log2Floor(sourceSize) - 6);
        env.irradianceSh = gl::Texture(GL_RGBA32F, 9, 1);
        mSh.use();
        mSh.set("uSize", std::max(1, sourceSize >> lod));
        mSh.set("uLod", float(lod));
        glBindImageTexture(IBL_OUT, env.irradianceSh.name(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                           GL_RGBA32F);
        glDispatchCompute(1, 1, 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                        GL_TEXTURE_UPDATE_BARRIER_BIT);
    } else {
        const int lod = std::max(0, log2Floor(sourceSize) - 4);
        const int size = kIrradianceMapSize;
        env.irradianceMap = gl::CubeTexture(GL_RGBA16F, size, 1);
        mIrradianceMap.use();
        mIrradianceMap.set("uSize", size);
        mIrradianceMap.set("uSourceSize", std::max(1, sourceSize >> lod));
        mIrradianceMap.set("uLod", float(lod));
        bindCubeImage(env.irradianceMap, 0, GL_RGBA16F);
        dispatchCube(size);
    }
    unbind();
    return env;
}

} // namespace cliphud
