#include "render/gl/cube_texture.h"

#include "render/gl/gl_error.h"
#include "render/gl/texture.h"

#include <string>

namespace cliphud::gl {

CubeTexture::CubeTexture(GLenum internalFormat, int size, int levels)
    : mFormat(internalFormat), mSize(size), mLevels(levels) {
    if (size <= 0 || levels <= 0) {
        throw GlError("cube map size and levels must be positive, got " + std::to_string(size) +
                      " and " + std::to_string(levels));
    }
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &name);
    glTextureStorage2D(name, levels, internalFormat, size, size);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER,
                        levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    mHandle = TextureHandle(name);
}

std::size_t CubeTexture::byteSize() const {
    return 6 * textureBytes(mFormat, mSize, mSize, 1, mLevels);
}

std::vector<float> CubeTexture::readLevel(int level) const {
    const int s = mSize >> level > 0 ? mSize >> level : 1;
    std::vector<float> texels(std::size_t(6) * std::size_t(s) * std::size_t(s) * 4);
    glGetTextureImage(name(), level, GL_RGBA, GL_FLOAT, GLsizei(texels.size() * sizeof(float)),
                      texels.data());
    return texels;
}

} // namespace cliphud::gl
