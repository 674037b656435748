#pragma once
// A headless OpenGL 4.5 core context through EGL, with no window system: the EGL device
// platform (NVIDIA, and Mesa's software device) or Mesa's surfaceless platform, drawing into an
// offscreen RGBA8 + depth framebuffer of the requested size.
//
// CLIPHUD_EGL_PLATFORM=device|surfaceless forces one platform; otherwise device is tried first.

#include "app/platform/gl_context.h"
#include "render/gl/framebuffer.h"
#include "render/gl/texture.h"

#include <memory>

namespace cliphud {

class EglContext final : public GlContext {
public:
    EglContext(int width, int height, bool debug = true);
    ~EglContext() override;
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void resize(int width, int height);
    RenderTarget target() const override;
    void present() override;
    std::string description() const override;

    struct Native; // EGL handles, kept out of this header

private:
    std::unique_ptr<Native> mNative;
    gl::Texture mColour;
    gl::Texture mDepth;
    gl::Framebuffer mFramebuffer;
    int mWidth = 0;
    int mHeight = 0;
};

} // namespace cliphud
