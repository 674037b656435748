#include "render/renderer.h"

#include <glm/gtc/matrix_inverse.hpp>

namespace cliphud {

Renderer::Renderer()
    : mForward(gl::Program::graphics("forward.vert", "forward.frag")),
      mSky(gl::Program::graphics("fullscreen.vert", "sky.frag")),
      mTonemap(gl::Program::compute("tonemap.comp")) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    mEmptyVao = gl::VertexArrayHandle(vao);
}

void Renderer::ensureTargets(int width, int height) {
    if (mHdr && mHdr.width() == width && mHdr.height() == height) {
        return;
    }
    mHdr = gl::Texture(GL_RGBA16F, width, height);
    mDepth = gl::Texture(GL_DEPTH_COMPONENT32F, width, height);
    mLdr = gl::Texture(GL_RGBA8, width, height);
    mHdrFramebuffer = gl::Framebuffer({&mHdr}, &mDepth);
    mLdrFramebuffer = gl::Framebuffer({&mLdr}, nullptr);
}

void Renderer::render(const Scene& scene, const GpuScene& gpu, const Camera& camera,
                      const RenderTarget& target, const RenderOptions& options) {
    if (target.width <= 0 || target.height <= 0) {
        return; // a minimised window: nothing to draw into
    }
    ensureTargets(target.width, target.height);
    const float aspect = float(target.width) / float(target.height);
    const glm::mat4 view = camera.view();
    const glm::mat4 proj = camera.projection(aspect);
    const glm::mat4 viewProj = proj * view;

    glBindFramebuffer(GL_FRAMEBUFFER, mHdrFramebuffer.name());
    glViewport(0, 0, target.width, target.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    const float clearColour[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float clearDepth = 1.0f;
    glClearNamedFramebufferfv(mHdrFramebuffer.name(), GL_COLOR, 0, clearColour);
    glClearNamedFramebufferfv(mHdrFramebuffer.name(), GL_DEPTH, 0, &clearDepth);

    mForward.use();
    mForward.set("uViewProj", viewProj);
    mForward.set("uEye", camera.eye);
    mForward.set("uSunDirection", glm::normalize(scene.sun.direction));
    mForward.set("uSunRadiance", scene.sun.colour * scene.sun.intensity);
    mForward.set("uSkyZenith", scene.skyZenith);
    mForward.set("uSkyHorizon", scene.skyHorizon);
    const Material fallback;
    for (const GpuDraw& draw : gpu.draws()) {
        const GpuPrimitive& prim = gpu.primitives()[std::size_t(draw.primitive)];
        const Material& mat =
            draw.material >= 0 ? scene.materials[std::size_t(draw.material)] : fallback;
        const glm::mat4& model = scene.nodes[std::size_t(draw.node)].world;
        mForward.set("uModel", model);
        mForward.set("uNormalMatrix", glm::inverseTranspose(glm::mat3(model)));
        mForward.set("uBaseColour", mat.baseColor);
        mForward.set("uMetallic", mat.metallic);
        mForward.set("uRoughness", mat.roughness);
        mForward.set("uEmissive", mat.emissive);
        glBindVertexArray(prim.vao.get());
        if (prim.indexed) {
            glDrawElements(GL_TRIANGLES, prim.count, GL_UNSIGNED_INT, nullptr);
        } else {
            glDrawArrays(GL_TRIANGLES, 0, prim.count);
        }
    }

    // Sky last, only where nothing was drawn: the triangle sits on the far plane.
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    mSky.use();
    mSky.set("uInvViewProj", glm::inverse(proj * glm::mat4(glm::mat3(view))));
    mSky.set("uSunDirection", glm::normalize(scene.sun.direction));
    mSky.set("uSunRadiance", scene.sun.colour * scene.sun.intensity);
    mSky.set("uSkyZenith", scene.skyZenith);
    mSky.set("uSkyHorizon", scene.skyHorizon);
    glBindVertexArray(mEmptyVao.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);

    mTonemap.use();
    mTonemap.set("uExposure", options.exposure);
    glBindTextureUnit(0, mHdr.name());
    glBindImageTexture(0, mLdr.name(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    glDispatchCompute(GLuint((target.width + 7) / 8), GLuint((target.height + 7) / 8), 1);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);

    glBlitNamedFramebuffer(mLdrFramebuffer.name(), target.framebuffer, 0, 0, target.width,
                           target.height, 0, 0, target.width, target.height, GL_COLOR_BUFFER_BIT,
                           GL_NEAREST);
    glBindVertexArray(0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
}

} // namespace cliphud
