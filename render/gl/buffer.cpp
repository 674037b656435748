#include "render/gl/buffer.h"

namespace cliphud::gl {

Buffer::Buffer(const void* data, std::size_t bytes, GLbitfield flags) : mBytes(bytes) {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    // Zero-byte storage is an error in GL; keep one byte so empty meshes stay legal objects.
    glNamedBufferStorage(name, GLsizeiptr(bytes > 0 ? bytes : 1), bytes > 0 ? data : nullptr,
                         flags);
    mHandle = BufferHandle(name);
}

} // namespace cliphud::gl
