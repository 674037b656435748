// The bloom pass on images made for it: a bright point spreads a halo that is symmetric about
// it, falls off with distance and adds no more light than the point had above the threshold
// (times bloom.intensity); an image below the threshold's knee passes through unchanged, bit
// for bit; the chain is as long as bloom.mips asks, shorter for a small image.

#include "render/gl/texture.h"
#include "render/graph/frame_graph.h"
#include "render/graph/target_pool.h"
#include "render/passes/bloom_pass.h"
#include "tests/support/gl_test.h"

#include <cmath>
#include <vector>

namespace cliphud::test {
namespace {

class BloomPassTest : public GlTest {};

struct Rgba {
    std::vector<float> texels; // RGBA, row 0 first
    int width = 0;
    int height = 0;
    float r(int x, int y) const { return texels[(std::size_t(y) * std::size_t(width) + x) * 4]; }
};

// `input` (RGBA) through the bloom pass; the bloomed colour read back.
Rgba bloom(const Rgba& input, const BloomOptions& options) {
    gl::Texture hdr(GL_RGBA16F, input.width, input.height);
    glTextureSubImage2D(hdr.name(), 0, 0, 0, input.width, input.height, GL_RGBA, GL_FLOAT,
                        input.texels.data());
    FrameGraph graph;
    const ResourceId in =
        graph.importTarget("hdr", {GL_RGBA16F, input.width, input.height, 1, 1}, hdr.name(), 0);
    BloomPass pass;
    const ResourceId out = pass.add(graph, in, options, "test");
    Rgba result{std::vector<float>(input.texels.size()), input.width, input.height};
    graph.addPass("readback", "test", [&](PassBuilder& b) {
        b.read(out);
        b.markOutput();
        return [&result, out](PassContext& ctx) {
            glGetTextureImage(ctx.texture(out), 0, GL_RGBA, GL_FLOAT,
                              GLsizei(result.texels.size() * sizeof(float)), result.texels.data());
        };
    });
    graph.compile();
    TargetPool pool;
    graph.execute(pool, nullptr);
    return result;
}

Rgba uniform(int width, int height, float value) {
    Rgba image{std::vector<float>(std::size_t(width) * std::size_t(height) * 4, value), width,
               height};
    for (std::size_t i = 3; i < image.texels.size(); i += 4) {
        image.texels[i] = 1.0f;
    }
    return image;
}

TEST_F(BloomPassTest, BrightPointSpreadsASymmetricBoundedHalo) {
    // A 2x2 point at the centre of a 64x64 image: its centre (32, 32) is a texel corner at every
    // level of the chain, so the halo must be symmetric about it across both axes and diagonals.
    const int n = 64;
    const float bright = 100.0f;
    Rgba input = uniform(n, n, 0.0f);
    for (int y = 31; y <= 32; ++y) {
        for (int x = 31; x <= 32; ++x) {
            for (int c = 0; c < 3; ++c) {
                input.texels[(std::size_t(y) * n + x) * 4 + std::size_t(c)] = bright;
            }
        }
    }
    BloomOptions options;
    options.threshold = 1.0f;
    options.knee = 0.5f;
    options.intensity = 0.5f;
    options.mips = 4;
    const Rgba out = bloom(input, options);

    double added = 0.0;
    float worstAsymmetry = 0.0f;
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            const float glow = out.r(x, y) - input.r(x, y);
            EXPECT_GE(glow, -1e-3f) << x << "," << y; // bloom only adds light
            added += double(glow);
            // Mirror about x = 32, about y = 32, and across the diagonal.
            for (float other :
                 {out.r(n - 1 - x, y) - input.r(n - 1 - x, y),
                  out.r(x, n - 1 - y) - input.r(x, n - 1 - y), out.r(y, x) - input.r(y, x)}) {
                worstAsymmetry = std::max(worstAsymmetry, std::fabs(glow - other));
            }
        }
    }
    // Half-float storage rounds to about 1e-3 of a value; the glow near the point is ~1.
    EXPECT_LT(worstAsymmetry, 0.01f);
    // The light above the threshold (the knee is met by then), times the intensity: the filters
    // keep the mean, and the border is far enough for nothing to be lost beyond it.
    const double above = 4.0 * 3.0 * double(bright - options.threshold) / 3.0; // red channel
    EXPECT_LE(added, double(options.intensity) * above * 1.02);
    EXPECT_GE(added, double(options.intensity) * above * 0.9);
    // It spreads: a ring well outside the point is lit, and less than nearer in.
    const float near = out.r(36, 32);
    const float far = out.r(44, 32);
    EXPECT_GT(far, 1e-3f);
    EXPECT_GT(near, far);
    EXPECT_GT(out.r(40, 40), 0.0f);
}

TEST_F(BloomPassTest, UniformImageUnderTheKneeIsUnchanged) {
    // The knee starts at threshold * (1 - knee) = 0.5: 0.375 everywhere (exact in half floats,
    // so the comparison can be exact) adds nothing.
    Rgba input = uniform(48, 30, 0.375f);
    BloomOptions options;
    options.threshold = 1.0f;
    options.knee = 0.5f;
    options.intensity = 1.0f;
    const Rgba out = bloom(input, options);
    for (std::size_t i = 0; i < input.texels.size(); ++i) {
        ASSERT_EQ(out.texels[i], input.texels[i]) << "texel " << i / 4;
    }
}

TEST_F(BloomPassTest, UniformImageAboveTheThresholdBrightensEvenly) {
    // 3 everywhere, threshold 1, no knee: every pixel gains intensity * (3 - 1), the edges too
    // (edge texels are clamped, not black).
    Rgba input = uniform(40, 24, 3.0f);
    BloomOptions options;
    options.threshold = 1.0f;
    options.knee = 0.0f;
    options.intensity = 0.25f;
    const Rgba out = bloom(input, options);
    for (int y = 0; y < 24; ++y) {
        for (int x = 0; x < 40; ++x) {
            ASSERT_NEAR(out.r(x, y), 3.0f + 0.25f * 2.0f, 0.01f) << x << "," << y;
        }
    }
}

TEST(BloomLevels, ChainIsAsLongAsAskedOrAsTheImageAllows) {
    EXPECT_EQ(BloomPass::levelCount(1920, 1080, 6), 6);
    EXPECT_EQ(BloomPass::levelCount(1920, 1080, 1), 1);
    EXPECT_EQ(BloomPass::levelCount(16, 16, 6), 4); // 8, 4, 2, 1
    EXPECT_EQ(BloomPass::levelCount(1, 1, 6), 1);
}

} // namespace
} // namespace cliphud::test
