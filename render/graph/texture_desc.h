#pragma once
// What a render target is: format, size, samples, mip levels. Two targets with equal
// descriptions are interchangeable, which is what lets the pool hand one pass's texture to the
// next pass that needs the same kind.

#include <epoxy/gl.h>

#include <cstddef>

namespace cliphud {

struct TextureDesc {
    GLenum format = GL_RGBA8;
    int width = 0;
    int height = 0;
    int samples = 1;
    int levels = 1;

    bool operator==(const TextureDesc& o) const {
        return format == o.format && width == o.width && height == o.height &&
               samples == o.samples && levels == o.levels;
    }
    std::size_t byteSize() const;
};

const char* formatName(GLenum format);

} // namespace cliphud
