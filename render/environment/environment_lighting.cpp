#include "render/environment/environment_lighting.h"

#include "render/environment/brdf_lut.h"
#include "shaders/environment_interface.h"

#include <glm/gtc/matrix_transform.hpp>

namespace cliphud {

glm::mat3 environmentLookupRotation(float degrees) {
    // The environment turned by +degrees (counter-clockwise seen from above) shows at world
    // direction d what it had at R^-1 d.
    const glm::mat4 r = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0));
    return glm::transpose(glm::mat3(r));
}

EnvironmentLighting::EnvironmentLighting() : mBrdfLut(makeBrdfLut()) {}

void EnvironmentLighting::update(const EnvironmentRequest& request) {
    if (!request.present()) {
        release();
        return;
    }
    if (mMaps && mHeld.sameAs(request)) {
        return;
    }
    if (!mPrefilter) {
        mPrefilter = std::make_unique<EnvironmentPrefilter>();
    }
    mMaps.reset(); // the old textures go before the new ones are made
    mMaps = std::make_unique<PrefilteredEnvironment>(mPrefilter->prefilter(request));
    mHeld = request;
}

void EnvironmentLighting::release() {
    mMaps.reset();
    mHeld = EnvironmentRequest();
}

void EnvironmentLighting::bind(const gl::Program& p, const EnvironmentOptions& options) const {
    int mode = ENV_IRRADIANCE_NONE;
    if (mMaps) {
        mode = mMaps->irradianceSh ? ENV_IRRADIANCE_SH : ENV_IRRADIANCE_MAP;
    }
    p.set("uEnvIrradiance", mode);
    p.set("uEnvRotation", environmentLookupRotation(options.rotation));
    p.set("uEnvIntensity", options.intensity);
    p.set("uEnvMipCount", mMaps ? float(mMaps->knobs.mipCount) : 1.0f);
    glBindTextureUnit(ENV_UNIT_BRDF_LUT, mBrdfLut.name());
    glBindTextureUnit(ENV_UNIT_SOURCE, mMaps ? mMaps->source.name() : 0);
    glBindTextureUnit(ENV_UNIT_RADIANCE, mMaps ? mMaps->radiance.name() : 0);
    glBindTextureUnit(ENV_UNIT_IRRADIANCE_SH, mMaps ? mMaps->irradianceSh.name() : 0);
    glBindTextureUnit(ENV_UNIT_IRRADIANCE_MAP, mMaps ? mMaps->irradianceMap.name() : 0);
}

void EnvironmentLighting::unbind() {
    for (GLuint unit : {ENV_UNIT_SOURCE, ENV_UNIT_RADIANCE, ENV_UNIT_IRRADIANCE_SH,
                        ENV_UNIT_IRRADIANCE_MAP, ENV_UNIT_BRDF_LUT}) {
        glBindTextureUnit(unit, 0);
    }
}

} // namespace cliphud
