#pragma once
// Where a frame ends up: a framebuffer of the current context (0 for a window's back buffer)
// and its size in pixels. The renderer never asks who made it.

#include <epoxy/gl.h>

namespace cliphud {

struct RenderTarget {
    GLuint framebuffer = 0;
    int width = 0;
    int height = 0;
};

} // namespace cliphud
