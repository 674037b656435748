// The Hi-Z pyramid the trace walks: every level of it, at sizes whose levels go odd, thin or
// clamp at 1, equals the pyramid built one level at a time by the mip rule (each texel the
// closest of its 2x2, the last of an odd row or column taking the third), and every texel is
// the closest depth of exactly the full-resolution rectangle the trace takes its cell to be.
// Sizes with more than five levels above level 0 have their top levels built by the last work
// group to finish, from what all the others wrote, so that hand-over is checked too, and that
// it works again on the next build (the counter it finds the last group by goes back to zero).

#include "render/gl/texture.h"
#include "render/passes/hiz_pyramid.h"
#include "tests/support/gl_test.h"

#include <algorithm>
#include <random>
#include <vector>

namespace cliphud::test {
namespace {

class HiZPyramidTest : public GlTest {};

struct Level {
    int width = 0;
    int height = 0;
    std::vector<float> texels; // row-major, row 0 first
    float at(int x, int y) const { return texels[std::size_t(y) * std::size_t(width) + x]; }
};

// The mip rule, one level from the one below, as the old one-dispatch-per-level build did it.
Level halve(const Level& below) {
    Level out;
    out.width = std::max(1, below.width / 2);
    out.height = std::max(1, below.height / 2);
    out.texels.resize(std::size_t(out.width) * std::size_t(out.height));
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            int ex = (below.width & 1) && x == out.width - 1 ? 3 : 2;
            int ey = (below.height & 1) && y == out.height - 1 ? 3 : 2;
            float m = 1.0f;
            for (int j = 0; j < ey; ++j) {
                for (int i = 0; i < ex; ++i) {
                    m = std::min(m, below.at(std::min(2 * x + i, below.width - 1),
                                             std::min(2 * y + j, below.height - 1)));
                }
            }
            out.texels[std::size_t(y) * std::size_t(out.width) + x] = m;
        }
    }
    return out;
}

// The full-resolution pixels a level-k texel covers, as the trace's cells assume: 2^k a side,
// the last of a row or column up to the border.
float footprintMin(const Level& full, int k, int x, int y, int levelWidth, int levelHeight) {
    int x0 = x << k, y0 = y << k;
    int x1 = x == levelWidth - 1 ? full.width : (x + 1) << k;
    int y1 = y == levelHeight - 1 ? full.height : (y + 1) << k;
    float m = 1.0f;
    for (int j = y0; j < y1; ++j) {
        for (int i = x0; i < x1; ++i) {
            m = std::min(m, full.at(i, j));
        }
    }
    return m;
}

// The full pyramid's level count by the mip rule, down to 1x1.
int fullLevels(int width, int height) {
    int levels = 1;
    while (width > 1 || height > 1) {
        width = std::max(1, width / 2);
        height = std::max(1, height / 2);
        ++levels;
    }
    return levels;
}

// Every level of `pyramid` against the mip rule and against the cells the trace assumes.
void checkLevels(const Level& full, const gl::Texture& pyramid, int levels) {
    Level expected = full;
    for (int k = 0; k < levels; ++k) {
        if (k > 0) {
            expected = halve(expected);
        }
        std::vector<float> got(std::size_t(expected.width) * std::size_t(expected.height));
        glGetTextureImage(pyramid.name(), k, GL_RED, GL_FLOAT, GLsizei(got.size() * sizeof(float)),
                          got.data());
        int wrong = 0;
        int notFootprint = 0;
        for (int y = 0; y < expected.height; ++y) {
            for (int x = 0; x < expected.width; ++x) {
                float g = got[std::size_t(y) * std::size_t(expected.width) + x];
                wrong += g != expected.at(x, y);
                notFootprint += g != footprintMin(full, k, x, y, expected.width, expected.height);
            }
        }
        EXPECT_EQ(wrong, 0) << "level " << k << " (" << expected.width << "x" << expected.height
                            << ") differs from the mip rule";
        EXPECT_EQ(notFootprint, 0) << "level " << k << " is not the minimum of its cells";
    }
}

void checkSize(int width, int height, int builds = 1) {
    SCOPED_TRACE(testing::Message() << width << "x" << height);
    const int levels = HiZPyramid::levelCount(width, height);
    EXPECT_EQ(levels, std::min(fullLevels(width, height), HiZPyramid::kMaxLevels));
    gl::Texture pyramid(GL_R32F, width, height, 1, levels);
    HiZPyramid builder;
    for (int build = 0; build < builds; ++build) {
        SCOPED_TRACE(testing::Message() << "build " << build + 1);
        std::mt19937 rng(unsigned(width * 7919 + height + build));
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        Level full{width, height, {}};
        for (int i = 0; i < width * height; ++i) {
            // Some far plane (1.0) texels, as the sky writes, and a spread of nearer ones.
            float u = unit(rng);
            full.texels.push_back(u < 0.2f ? 1.0f : unit(rng));
        }
        gl::Texture depth(GL_DEPTH_COMPONENT32F, width, height);
        glTextureSubImage2D(depth.name(), 0, 0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT,
                            full.texels.data());
        builder.build(depth.name(), pyramid.name(), width, height);
        checkLevels(full, pyramid, levels);
    }
}
TEST_F(HiZPyramidTest, OnePixel) {
    checkSize(1, 1);
}
TEST_F(HiZPyramidTest, OneRowAndOneColumn) {
    checkSize(37, 1);
    checkSize(1, 70);
}
TEST_F(HiZPyramidTest, OddLevelsEverywhere) {
    checkSize(97, 55);
}
TEST_F(HiZPyramidTest, HalfOf1080p) {
    checkSize(960, 540);
}
// Eleven levels by the mip rule, eight kept: the last group builds levels 6 and 7 (30x16,
// 15x8) from the 1,980 groups' level 5; built twice, so the counter is back at zero.
TEST_F(HiZPyramidTest, Full1080pBuiltTwice) {
    checkSize(1920, 1080, 2);
}
// Seven levels: the tail is one level; and thin ones whose heights clamp at 1 early.
TEST_F(HiZPyramidTest, TailOfOneLevelAndThinImages) {
    checkSize(127, 70);
    checkSize(2049, 67);
    checkSize(4097, 3);
}
TEST_F(HiZPyramidTest, Ultra4k) {
    checkSize(3840, 2160);
}

} // namespace
} // namespace cliphud::test
