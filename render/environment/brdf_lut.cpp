#include "render/environment/brdf_lut.h"

#include "render/gl/program.h"
#include "render/passes/compute_dispatch.h"
#include "shaders/environment_interface.h"

namespace cliphud {

gl::Texture makeBrdfLut(int size, int samples) {
    gl::Texture lut(GL_RG16F, size, size);
    const gl::Program program = gl::Program::compute("ibl_brdf_lut.comp");
    program.use();
    program.set("uSize", size);
    program.set("uSamples", samples);
    glBindImageTexture(IBL_OUT, lut.name(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
    dispatchOver(size, size);
    glBindImageTexture(IBL_OUT, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
    glUseProgram(0);
    return lut;
}

} // namespace cliphud
