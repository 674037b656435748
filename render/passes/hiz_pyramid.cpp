#include "render/passes/hiz_pyramid.h"

#include "render/passes/compute_dispatch.h"
#include "shaders/screen_interface.h"

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

constexpr int kLevelsPerDispatch = HIZ_LEVELS_PER_DISPATCH;

int levelExtent(int size, int level) {
    for (int i = 0; i < level; ++i) {
        size = std::max(1, size / 2);
    }
    return size;
}

} // namespace

HiZPyramid::HiZPyramid() : mProgram(gl::Program::compute("hiz_build.comp")) {}

int HiZPyramid::levelCount(int width, int height) {
    return 1 + int(std::floor(std::log2(double(std::max({width, height, 1})))));
}

void HiZPyramid::build(GLuint depth, GLuint pyramid, int width, int height) const {
    const int levels = levelCount(width, height);
    mProgram.use();
    int source = 0;
    do {
        // Levels this dispatch builds above `source` (none only for a 1x1 pyramid).
        const int count = std::min(kLevelsPerDispatch, levels - 1 - source);
        const bool first = source == 0;
        mProgram.set("uSourceLevel", source);
        mProgram.set("uSourceSize",
                     glm::ivec2(levelExtent(width, source), levelExtent(height, source)));
        mProgram.set("uLevels", count);
        mProgram.set("uCopySource", first ? 1 : 0);
        glBindTextureUnit(HIZ_IN_SOURCE, first ? depth : pyramid);
        glBindImageTexture(HIZ_OUT_COPY, pyramid, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        // Units of levels this dispatch does not build still need a valid level; never written.
        for (int k = 1; k <= kLevelsPerDispatch; ++k) {
            glBindImageTexture(GLuint(k), pyramid, std::min(source + k, levels - 1), GL_FALSE, 0,
                               GL_WRITE_ONLY, GL_R32F);
        }
        const int top = source + count;
        dispatchGroups(levelExtent(width, top), levelExtent(height, top));
        source = top;
    } while (source < levels - 1);
    unbindUnits(kLevelsPerDispatch + 1);
}

} // namespace cliphud
