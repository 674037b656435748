#include "render/graph/texture_desc.h"

#include "render/gl/texture.h"

namespace cliphud {

std::size_t TextureDesc::byteSize() const {
    return gl::textureBytes(format, width, height, samples, levels);
}

const char* formatName(GLenum format) {
    switch (format) {
    case GL_RGBA8:
        return "RGBA8";
    case GL_RGBA16F:
        return "RGBA16F";
    case GL_RGBA32F:
        return "RGBA32F";
    case GL_R32F:
        return "R32F";
    case GL_RG16F:
        return "RG16F";
    case GL_DEPTH_COMPONENT32F:
        return "DEPTH32F";
    case GL_DEPTH_COMPONENT24:
        return "DEPTH24";
    case GL_R11F_G11F_B10F:
        return "R11G11B10F";
    default:
        return "other";
    }
}

} // namespace cliphud
