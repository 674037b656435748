#include "render/passes/hiz_pyramid.h"

#include "render/passes/compute_dispatch.h"
#include "shaders/screen_interface.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cliphud {
namespace {

static_assert(HiZPyramid::kMaxLevels == 1 + HIZ_GROUP_LEVELS + HIZ_TAIL_LEVELS,
              "hiz_build.comp writes level 0, the group levels and the tail, one unit each");

int levelExtent(int size, int level) {
    for (int i = 0; i < level; ++i) {
        size = std::max(1, size / 2);
    }
    return size;
}

const std::uint32_t kZero = 0;

} // namespace

HiZPyramid::HiZPyramid()
    : mProgram(gl::Program::compute("hiz_build.comp")), mGroupsDone(&kZero, sizeof kZero) {}

int HiZPyramid::levelCount(int width, int height) {
    const int full = 1 + int(std::floor(std::log2(double(std::max({width, height, 1})))));
    return std::min(full, kMaxLevels);
}

void HiZPyramid::build(GLuint depth, GLuint pyramid, int width, int height) const {
    const int levels = levelCount(width, height);
    const int groupLevels = std::min(HIZ_GROUP_LEVELS, levels - 1);
    mProgram.use();
    mProgram.set("uSize", glm::ivec2(width, height));
    mProgram.set("uLevels", groupLevels);
    mProgram.set("uTail", levels - 1 - groupLevels);
    glBindTextureUnit(HIZ_IN_SOURCE, depth);
    // Units of levels the pyramid lacks still need a valid level; never written.
    for (int k = 0; k < kMaxLevels; ++k) {
        glBindImageTexture(GLuint(k), pyramid, std::min(k, levels - 1), GL_FALSE, 0, GL_READ_WRITE,
                           GL_R32F);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HIZ_COUNTER, mGroupsDone.name());
    dispatchGroups(levelExtent(width, groupLevels), levelExtent(height, groupLevels));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HIZ_COUNTER, 0);
    unbindUnits(kMaxLevels);
}

} // namespace cliphud
