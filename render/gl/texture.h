#pragma once
// An immutable-storage 2D texture (optionally multisampled) that knows its own size, so the
// renderer can report the memory of the targets it holds.

#include "render/gl/handle.h"

#include <cstddef>

namespace cliphud::gl {

class Texture {
public:
    Texture() = default;
    // samples > 1 makes a GL_TEXTURE_2D_MULTISAMPLE texture; levels applies to 2D only.
    Texture(GLenum internalFormat, int width, int height, int samples = 1, int levels = 1);

    GLuint name() const { return mHandle.get(); }
    int width() const { return mWidth; }
    int height() const { return mHeight; }
    int samples() const { return mSamples; }
    GLenum internalFormat() const { return mFormat; }
    explicit operator bool() const { return bool(mHandle); }
    // Bytes of GPU memory the texel storage takes (all levels and samples).
    std::size_t byteSize() const;

private:
    TextureHandle mHandle;
    GLenum mFormat = 0;
    int mWidth = 0;
    int mHeight = 0;
    int mSamples = 1;
    int mLevels = 1;
};

// Bytes per texel of the sized internal formats the renderer uses; 0 for an unknown format.
std::size_t bytesPerTexel(GLenum internalFormat);

// Bytes of a texture's storage: every mip level (halving, at least 1) times its samples.
std::size_t textureBytes(GLenum internalFormat, int width, int height, int samples, int levels);

} // namespace cliphud::gl
