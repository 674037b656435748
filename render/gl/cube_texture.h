#pragma once
// An immutable-storage cube map texture (six square faces, optionally mipmapped) that knows its
// own size, for the environment's prefiltered maps; and reading one level back (tests, bench).

#include "render/gl/handle.h"

#include <cstddef>
#include <vector>

namespace cliphud::gl {

class CubeTexture {
public:
    CubeTexture() = default;
    // Trilinear filtering across mips (levels > 1), clamped at the edges (seamless filtering
    // across faces is the context's GL_TEXTURE_CUBE_MAP_SEAMLESS, which the renderer enables).
    CubeTexture(GLenum internalFormat, int size, int levels);

    GLuint name() const { return mHandle.get(); }
    int size() const { return mSize; }
    int levels() const { return mLevels; }
    explicit operator bool() const { return bool(mHandle); }
    std::size_t byteSize() const;
    // Level `level` as RGBA floats, faces in GL order (+X -X +Y -Y +Z -Z), each row by row from
    // t = -1: 6 * s * s * 4 floats for s = max(1, size >> level).
    std::vector<float> readLevel(int level) const;

private:
    TextureHandle mHandle;
    GLenum mFormat = 0;
    int mSize = 0;
    int mLevels = 1;
};

} // namespace cliphud::gl
