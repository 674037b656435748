#pragma once
// An immutable-storage buffer object filled once at creation (meshes, constant tables).

#include "render/gl/handle.h"

#include <cstddef>

namespace cliphud::gl {

class Buffer {
public:
    Buffer() = default;
    // flags: glNamedBufferStorage flags; 0 makes it GPU-only after the upload.
    Buffer(const void* data, std::size_t bytes, GLbitfield flags = 0);

    GLuint name() const { return mHandle.get(); }
    std::size_t byteSize() const { return mBytes; }

private:
    BufferHandle mHandle;
    std::size_t mBytes = 0;
};

} // namespace cliphud::gl
