#pragma once
// The closest-depth pyramid Hi-Z tracing walks: level 0 a copy of the depth buffer, each level
// above it the minimum (closest) window depth of the 2x2 texels below, the last texel of a row
// or column widened to the border where the level below is odd (see hiz_build.comp). Built in
// one compute dispatch: the work groups build five levels each from their own rectangles, the
// last group to finish builds the rest. That caps the pyramid at eight levels (the image units a
// compute shader has on NVIDIA's GL), cells of 128 pixels at the top: the trace's coarsest step.

#include "render/gl/buffer.h"
#include "render/gl/program.h"

namespace cliphud {

class HiZPyramid {
public:
    static constexpr int kMaxLevels = 8;

    HiZPyramid();
    // Levels of the pyramid over width x height: down to 1x1 by the mip rule, at most kMaxLevels.
    static int levelCount(int width, int height);
    // Fills every level of `pyramid` (GL_R32F, levelCount levels of width x height) from the
    // depth texture `depth` (level 0 of it read, same size), then a barrier for later reads.
    void build(GLuint depth, GLuint pyramid, int width, int height) const;

private:
    gl::Program mProgram;
    gl::Buffer mGroupsDone; // the last group's counter, zero between builds
};

} // namespace cliphud
