#include "render/gl/framebuffer.h"

#include "render/gl/gl_error.h"

#include <string>
#include <vector>

namespace cliphud::gl {

Framebuffer::Framebuffer(const std::vector<const Texture*>& colours, const Texture* depth) {
    GLuint name = 0;
    glCreateFramebuffers(1, &name);
    mHandle = FramebufferHandle(name);
    std::vector<GLenum> drawBuffers;
    GLenum attachment = GL_COLOR_ATTACHMENT0;
    for (const Texture* colour : colours) {
        glNamedFramebufferTexture(name, attachment, colour->name(), 0);
        drawBuffers.push_back(attachment++);
    }
    if (depth != nullptr) {
        glNamedFramebufferTexture(name, GL_DEPTH_ATTACHMENT, depth->name(), 0);
    }
    if (drawBuffers.empty()) {
        glNamedFramebufferDrawBuffer(name, GL_NONE);
    } else {
        glNamedFramebufferDrawBuffers(name, GLsizei(drawBuffers.size()), drawBuffers.data());
    }
    GLenum status = glCheckNamedFramebufferStatus(name, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw GlError("framebuffer incomplete (status 0x" + std::to_string(status) + ")");
    }
}

} // namespace cliphud::gl
