#include "render/gl/texture.h"

#include "render/gl/gl_error.h"

#include <string>

namespace cliphud::gl {

Texture::Texture(GLenum internalFormat, int width, int height, int samples, int levels)
    : mFormat(internalFormat), mWidth(width), mHeight(height), mSamples(samples), mLevels(levels) {
    if (width <= 0 || height <= 0) {
        throw GlError("texture size must be positive, got " + std::to_string(width) + "x" +
                      std::to_string(height));
    }
    GLuint name = 0;
    if (samples > 1) {
        glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &name);
        glTextureStorage2DMultisample(name, samples, internalFormat, width, height, GL_TRUE);
    } else {
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        glTextureStorage2D(name, levels, internalFormat, width, height);
        glTextureParameteri(name, GL_TEXTURE_MIN_FILTER,
                            levels > 1 ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR);
        glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    mHandle = TextureHandle(name);
}

std::size_t Texture::byteSize() const {
    return textureBytes(mFormat, mWidth, mHeight, mSamples, mLevels);
}

std::size_t textureBytes(GLenum internalFormat, int width, int height, int samples, int levels) {
    std::size_t texels = 0;
    for (int level = 0; level < levels; ++level) {
        texels += std::size_t(width) * std::size_t(height);
        width = width > 1 ? width / 2 : 1;
        height = height > 1 ? height / 2 : 1;
    }
    return texels * std::size_t(samples) * bytesPerTexel(internalFormat);
}

std::size_t bytesPerTexel(GLenum internalFormat) {
    switch (internalFormat) {
    case GL_R8:
        return 1;
    case GL_RG8:
    case GL_R16F:
    case GL_DEPTH_COMPONENT16:
        return 2;
    case GL_RGBA8:
    case GL_SRGB8_ALPHA8:
    case GL_R32F:
    case GL_RG16F:
    case GL_RGB10_A2:
    case GL_R11F_G11F_B10F:
    case GL_DEPTH_COMPONENT24:
    case GL_DEPTH24_STENCIL8:
    case GL_DEPTH_COMPONENT32F:
        return 4;
    case GL_RGBA16F:
    case GL_RG32F:
    case GL_DEPTH32F_STENCIL8:
        return 8;
    case GL_RGBA32F:
        return 16;
    default:
        return 0;
    }
}

} // namespace cliphud::gl
