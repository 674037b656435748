#pragma once
// Helpers every screen-space compute pass shares: one 8x8 work group per tile of the target,
// and the barrier that makes what it stored visible to the passes after it.

#include <epoxy/gl.h>

namespace cliphud {

// Dispatches over width x height with 8x8 groups, then a barrier for later fetches, image
// loads and blits of what this pass stored.
inline void dispatchOver(int width, int height) {
    glDispatchCompute(GLuint((width + 7) / 8), GLuint((height + 7) / 8), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

// Unbinds texture and image units 0..count-1, so no later pass samples a stale target.
inline void unbindUnits(int count) {
    for (int i = 0; i < count; ++i) {
        glBindTextureUnit(GLuint(i), 0);
        glBindImageTexture(GLuint(i), 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    }
}

} // namespace cliphud
