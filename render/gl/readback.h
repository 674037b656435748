#pragma once
// Reads a framebuffer's first colour attachment (or the back buffer for framebuffer 0) into an
// Image, flipped so row 0 is the top of the picture.

#include "render/image.h"

#include <epoxy/gl.h>

namespace cliphud::gl {

Image readPixels(GLuint framebuffer, int width, int height);

} // namespace cliphud::gl
