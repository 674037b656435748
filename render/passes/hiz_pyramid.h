#pragma once
// The closest-depth pyramid Hi-Z tracing walks: level 0 a copy of the depth buffer, each level
// above it the minimum (closest) window depth of the 2x2 texels below, the last texel of a row
// or column widened to the border where the level below is odd (see hiz_build.comp). Built in
// one compute dispatch per five levels (two at 1080p) rather than one per level.

#include "render/gl/program.h"

namespace cliphud {

class HiZPyramid {
public:
    HiZPyramid();
    // Levels of a full pyramid over width x height (down to 1x1), as the mip rule counts them.
    static int levelCount(int width, int height);
    // Fills every level of `pyramid` (GL_R32F, levelCount levels of width x height) from the
    // depth texture `depth` (level 0 of it read, same size), then a barrier for later reads.
    void build(GLuint depth, GLuint pyramid, int width, int height) const;

private:
    gl::Program mProgram;
};

} // namespace cliphud
