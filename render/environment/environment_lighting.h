#pragma once
// The renderer's environment: the prefiltered textures of the environment it lights with now,
// what they were made from, and the BRDF table; binds them, with env.intensity and env.rotation,
// to any program that includes environment.glsl (the forward pass, the sky, the SSR composite).
// update() re-filters only when the request differs from the one held (the env-prefilter pass);
// a request without a source frees every environment texture.
//
// Contract: an OpenGL 4.5 context is current for the object's life.

#include "render/environment/environment_prefilter.h"
#include "render/environment/environment_request.h"
#include "render/environment/prefiltered_environment.h"
#include "render/gl/program.h"
#include "render/gl/texture.h"

#include <glm/glm.hpp>

#include <memory>

namespace cliphud {

// The world-to-environment rotation of the lookups: env.rotation degrees about +Y undone.
glm::mat3 environmentLookupRotation(float degrees);

class EnvironmentLighting {
public:
    EnvironmentLighting();

    // What the held textures were made from; null when there are none.
    const EnvironmentRequest* held() const { return mMaps ? &mHeld : nullptr; }
    // Prefilters `request` (one with a source) unless it is the one held.
    void update(const EnvironmentRequest& request);
    // Frees the environment textures (env.source=none); the BRDF table stays.
    void release();

    // Sets environment.glsl's uniforms and binds its textures (and the source cubemap for the
    // background) on their ENV_UNIT_* units.
    void bind(const gl::Program& program, const EnvironmentOptions& options) const;
    // Unbinds the ENV_UNIT_* units.
    static void unbind();

    const PrefilteredEnvironment* maps() const { return mMaps.get(); }
    const gl::Texture& brdfLut() const { return mBrdfLut; }
    // GPU memory of the environment textures (0 without an environment), the table apart.
    std::size_t byteSize() const { return mMaps ? mMaps->byteSize() : 0; }

private:
    std::unique_ptr<EnvironmentPrefilter> mPrefilter; // made on the first prefilter
    gl::Texture mBrdfLut;
    std::unique_ptr<PrefilteredEnvironment> mMaps;
    EnvironmentRequest mHeld;
};

} // namespace cliphud
