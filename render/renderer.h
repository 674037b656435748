#pragma once
// Draws a scene into a RenderTarget of the current GL context: a forward pass into a linear HDR
// target, the sky behind it, then tone mapping and sRGB encoding (a compute pass) and a copy
// into the target. Needs an OpenGL 4.5 core context to be current for its whole life.

#include "render/camera.h"
#include "render/gl/framebuffer.h"
#include "render/gl/program.h"
#include "render/gl/texture.h"
#include "render/render_target.h"
#include "render/scene/gpu_scene.h"
#include "render/scene/scene.h"

namespace cliphud {

struct RenderOptions {
    float exposure = 1.0f;
};

class Renderer {
public:
    Renderer();
    void render(const Scene& scene, const GpuScene& gpu, const Camera& camera,
                const RenderTarget& target, const RenderOptions& options = {});

private:
    void ensureTargets(int width, int height);

    gl::Program mForward;
    gl::Program mSky;
    gl::Program mTonemap;
    gl::VertexArrayHandle mEmptyVao;
    gl::Texture mHdr;
    gl::Texture mDepth;
    gl::Texture mLdr;
    gl::Framebuffer mHdrFramebuffer;
    gl::Framebuffer mLdrFramebuffer;
};

} // namespace cliphud
