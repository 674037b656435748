#pragma once
// Helpers every screen-space compute pass shares: one 8x8 work group per tile of the target,
// and the barrier that makes what it stored visible to the passes after it.

#include <epoxy/gl.h>

namespace cliphud {

// Dispatches groupsX x groupsY work groups, then a barrier for later fetches, image loads and
// blits of what the pass stored.
inline void dispatchGroups(int groupsX, int groupsY) {
    glDispatchCompute(GLuint(groupsX), GLuint(groupsY), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

// Dispatches over width x height with 8x8 groups (and the same barrier).
inline void dispatchOver(int width, int height) {
    dispatchGroups((width + 7) / 8, (height + 7) / 8);
}

// Unbinds texture and image units 0..count-1, so no later pass samples a stale target.
inline void unbindUnits(int count) {
    for (int i = 0; i < count; ++i) {
        glBindTextureUnit(GLuint(i), 0);
        glBindImageTexture(GLuint(i), 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    }
}

} // namespace cliphud
