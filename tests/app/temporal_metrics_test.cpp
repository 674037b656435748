// The steadiness measures of `cliphud bench ssr` (app/bench/temporal_metrics.h): the flicker of
// a still camera's pixels over frames, and the change of a moving camera's pixels after
// following each back to where its surface was a frame earlier.

#include "app/bench/temporal_metrics.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace cliphud {
namespace {

Image solid(int w, int h, std::uint8_t v) {
    Image img;
    img.width = w;
    img.height = h;
    img.pixels.assign(std::size_t(w) * std::size_t(h) * 4, v);
    return img;
}

PixelMask all(int w, int h) {
    PixelMask m(w, h);
    m.on.assign(m.on.size(), 1);
    return m;
}

TEST(StillFlicker, IdenticalFramesDoNotFlicker) {
    std::vector<Image> frames(32, solid(8, 4, 120));
    EXPECT_EQ(stillFlicker(frames, all(8, 4)), 0.0);
}

TEST(StillFlicker, AlternatingFramesFlickerByHalfTheirStep) {
    std::vector<Image> frames;
    for (int i = 0; i < 32; ++i) {
        frames.push_back(solid(8, 4, i % 2 ? 110 : 100));
    }
    EXPECT_NEAR(stillFlicker(frames, all(8, 4)), 5.0 / 255.0, 1e-12);
}

TEST(StillFlicker, OnlyMaskedPixelsAndTheWorstPercentCount) {
    // 20 x 10 pixels, some of whose red flickers between 0 and 250 (a deviation of 125): the
    // 99th percentile of 200 values is the 198th smallest, so 2 flickering pixels are above it
    // and 3 reach it; masked out, they do not count.
    auto flickering = [](int count) {
        std::vector<Image> frames;
        for (int i = 0; i < 8; ++i) {
            Image f = solid(20, 10, 50);
            for (int p = 0; p < count; ++p) {
                f.pixels[std::size_t(p) * 4] = i % 2 ? 250 : 0;
            }
            frames.push_back(f);
        }
        return frames;
    };
    PixelMask mask = all(20, 10);
    EXPECT_EQ(stillFlicker(flickering(2), mask), 0.0);
    EXPECT_NEAR(stillFlicker(flickering(3), mask), 125.0 / 255.0, 1e-12);
    mask.on[0] = mask.on[1] = mask.on[2] = 0;
    EXPECT_EQ(stillFlicker(flickering(3), mask), 0.0);
}

// A camera over the ground plane y = 0, drawn on the CPU: each pixel's ray meets the plane,
// whose colour is a smooth pattern fixed to the world (or, screenFixed, to the pixel).
struct Frame {
    Image image;
    std::vector<float> depth;
    PixelMask mask;
    glm::mat4 viewProj;
    glm::vec3 eye;
};

Frame drawGround(const glm::vec3& eye, bool screenFixed, int w = 96, int h = 54) {
    Frame f;
    f.eye = eye;
    const glm::mat4 proj = glm::perspective(glm::radians(55.0f), float(w) / float(h), 0.1f, 500.0f);
    f.viewProj = proj * glm::lookAt(eye, eye + glm::vec3(0.0f, -0.25f, 1.0f), {0, 1, 0});
    const glm::mat4 inv = glm::inverse(f.viewProj);
    f.image = solid(w, h, 0);
    f.depth.assign(std::size_t(w) * std::size_t(h) * 4, 1.0f);
    f.mask = PixelMask(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const float nx = (float(x) + 0.5f) / float(w) * 2.0f - 1.0f;
            const float ny = 1.0f - (float(y) + 0.5f) / float(h) * 2.0f;
            glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1, 1);
            const glm::vec3 p0 = glm::vec3(a) / a.w, p1 = glm::vec3(b) / b.w;
            if (p1.y >= p0.y) {
                continue; // sky
            }
            const glm::vec3 world = p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
            const glm::vec4 clip = f.viewProj * glm::vec4(world, 1.0f);
            f.depth[(std::size_t(h - 1 - y) * std::size_t(w) + std::size_t(x)) * 4] =
                clip.z / clip.w * 0.5f + 0.5f;
            const float u = screenFixed ? float(x) * 0.7f : world.x * 0.9f;
            const float v = screenFixed ? float(y) * 0.5f : world.z * 0.6f;
            const auto value = std::uint8_t(std::lround(127.0 + 100.0 * std::sin(u) * std::cos(v)));
            std::uint8_t* p = f.image.pixels.data() + (std::size_t(y) * std::size_t(w) + x) * 4;
            p[0] = p[1] = p[2] = value;
            f.mask.on[std::size_t(y) * std::size_t(w) + std::size_t(x)] = 1;
        }
    }
    return f;
}

ReprojectedChange change(const Frame& a, const Frame& b) {
    return reprojectedChange({&a.image, &a.depth, &a.mask, a.viewProj, a.eye},
                             {&b.image, &b.depth, &b.mask, b.viewProj, b.eye});
}

TEST(ReprojectedChange, AStaticCameraDoesNotChange) {
    const Frame a = drawGround({0.0f, 1.5f, 0.0f}, false);
    const ReprojectedChange c = change(a, a);
    EXPECT_GT(c.pixels, 500u);
    EXPECT_LT(c.mean, 1e-4); // pixel centres found again, up to float rounding
    EXPECT_LT(c.p99, 1e-4);
}

TEST(ReprojectedChange, APatternOnTheSurfaceFollowsItAcrossAMove) {
    // Driving 0.4 m forward: what was on the ground is found again where the ground went.
    const Frame a = drawGround({0.0f, 1.5f, 0.0f}, false);
    const Frame b = drawGround({0.0f, 1.5f, 0.4f}, false);
    const ReprojectedChange surface = change(a, b);
    EXPECT_GT(surface.pixels, 500u);
    // Left: the resampling of 8-bit pixels, far below what a pattern fixed to the screen shows.
    EXPECT_LT(surface.mean, 0.02);
    const ReprojectedChange screen =
        change(drawGround({0.0f, 1.5f, 0.0f}, true), drawGround({0.0f, 1.5f, 0.4f}, true));
    EXPECT_GT(screen.mean, 5.0 * surface.mean);
    EXPECT_GT(screen.p99, surface.p99);
}

TEST(ReprojectedChange, PixelsTheEarlierFrameDidNotShowAreLeftOut) {
    const Frame a = drawGround({0.0f, 1.5f, 0.0f}, false);
    const Frame b = drawGround({0.0f, 1.5f, 0.4f}, false);
    Frame hidden = a;
    hidden.mask.on.assign(hidden.mask.on.size(), 0); // nothing reflective a frame earlier
    EXPECT_EQ(change(hidden, b).pixels, 0u);
    Frame moved = a;
    for (std::size_t i = 0; i < moved.depth.size(); i += 4) {
        moved.depth[i] = moved.depth[i] < 1.0f ? moved.depth[i] * 0.999f : 1.0f; // nearer
    }
    EXPECT_LT(change(moved, b).pixels, change(a, b).pixels / 2);
}

TEST(Quantile, NearestRank) {
    std::vector<double> v{5, 1, 4, 2, 3};
    EXPECT_EQ(quantile(v, 0.0), 1.0);
    EXPECT_EQ(quantile(v, 0.5), 3.0);
    EXPECT_EQ(quantile(v, 0.99), 5.0);
    EXPECT_EQ(quantile(v, 1.0), 5.0);
    std::vector<double> none;
    EXPECT_EQ(quantile(none, 0.99), 0.0);
}

} // namespace
} // namespace cliphud
