#pragma once
// The one thing the renderer needs from whoever made the GL context: where to draw this frame
// and how to show it. Two providers: a GLFW window (the viewer) and a headless EGL context
// (batch renders, tests, benchmarks). Constructing a provider makes its context current.

#include "render/render_target.h"

#include <stdexcept>
#include <string>

namespace cliphud {

// The platform could not give us a context (no display, no EGL, no 4.5 core support).
class PlatformError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    // The framebuffer and size for the next frame (size 0x0 while a window is minimised).
    virtual RenderTarget target() const = 0;
    // Shows the frame: swaps a window's buffers; waits for the GPU when headless.
    virtual void present() = 0;
    // Which platform and device, for logs and `--stats`.
    virtual std::string description() const = 0;
};

} // namespace cliphud
