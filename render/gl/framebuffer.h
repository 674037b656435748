#pragma once
// A framebuffer object over textures the caller owns. Construction checks completeness, so a
// framebuffer that exists can be drawn into.

#include "render/gl/handle.h"
#include "render/gl/texture.h"

#include <vector>

namespace cliphud::gl {

class Framebuffer {
public:
    Framebuffer() = default;
    // Colour attachments in order (GL_COLOR_ATTACHMENT0...), then an optional depth texture.
    Framebuffer(const std::vector<const Texture*>& colours, const Texture* depth);

    GLuint name() const { return mHandle.get(); }
    explicit operator bool() const { return bool(mHandle); }

private:
    FramebufferHandle mHandle;
};

} // namespace cliphud::gl
