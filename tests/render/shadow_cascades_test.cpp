// The cascade fit (render/shadows/cascades.h), numerically: the splits run from near to far
// between the uniform and the logarithmic scheme; a cascade's size does not change as the
// camera turns; and with snapping, moving the camera moves the light-space origin by whole
// texels only, so the texel grid holds still in the world (without snapping it slides).

#include "render/shadows/cascades.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cliphud {
namespace {

TEST(ShadowCascades, SplitsBlendUniformAndLogarithmic) {
    const std::vector<float> uniform = cascadeSplits(1.0f, 100.0f, 4, 0.0f);
    const std::vector<float> logarithmic = cascadeSplits(1.0f, 100.0f, 4, 1.0f);
    ASSERT_EQ(uniform.size(), 5u);
    EXPECT_FLOAT_EQ(uniform[1], 1.0f + 99.0f / 4.0f);
    EXPECT_NEAR(logarithmic[2], 10.0f, 1e-4f); // sqrt(1 * 100)
    const std::vector<float> half = cascadeSplits(1.0f, 100.0f, 4, 0.5f);
    for (std::size_t i = 1; i < half.size(); ++i) {
        EXPECT_GT(half[i], half[i - 1]);
        EXPECT_NEAR(half[i], 0.5f * (uniform[i] + logarithmic[i]), 1e-4f);
    }
    EXPECT_FLOAT_EQ(half.front(), 1.0f);
    EXPECT_FLOAT_EQ(half.back(), 100.0f);
}

Camera roadCamera(glm::vec3 eye, float yawDegrees) {
    Camera c;
    c.eye = eye;
    const float yaw = glm::radians(yawDegrees);
    c.target = eye + glm::vec3(std::sin(yaw), -0.1f, -std::cos(yaw));
    c.fovY = glm::radians(60.0f);
    c.zNear = 0.1f;
    c.zFar = 1000.0f;
    return c;
}

const glm::vec3 kSun = glm::normalize(glm::vec3(-0.35f, -0.55f, -0.75f));

Bounds sceneBox() {
    Bounds b;
    b.add(glm::vec3(-50, 0, -200));
    b.add(glm::vec3(50, 20, 50));
    return b;
}

// The world origin's position in the cascade's map, in texels.
glm::vec2 originTexel(const CascadeFit& fit, int mapSize) {
    const glm::vec4 clip = fit.viewProj * glm::vec4(0, 0, 0, 1);
    return (glm::vec2(clip) * 0.5f + 0.5f) * float(mapSize);
}

TEST(ShadowCascades, SizeHoldsAsTheCameraTurns) {
    const CascadeFit a = fitCascade(roadCamera({0, 1.5f, 0}, 0.0f), 16.0f / 9.0f, 3.0f, 20.0f, kSun,
                                    2048, sceneBox(), true);
    for (float yaw : {10.0f, 45.0f, 133.0f, 270.0f}) {
        const CascadeFit b = fitCascade(roadCamera({0, 1.5f, 0}, yaw), 16.0f / 9.0f, 3.0f, 20.0f,
                                        kSun, 2048, sceneBox(), true);
        EXPECT_FLOAT_EQ(a.radius, b.radius);
        EXPECT_FLOAT_EQ(a.texelWorld, b.texelWorld);
    }
}

TEST(ShadowCascades, TheSphereHoldsTheSlice) {
    const Camera c = roadCamera({0, 1.5f, 0}, 30.0f);
    const float aspect = 16.0f / 9.0f;
    const CascadeFit fit = fitCascade(c, aspect, 3.0f, 20.0f, kSun, 1024, sceneBox(), false);
    const glm::mat4 inv = glm::inverse(c.projection(aspect) * c.view());
    for (float depth : {3.0f, 20.0f}) {
        for (int corner = 0; corner < 4; ++corner) {
            // The view ray through the corner, out to `depth` along the view axis.
            const glm::vec4 ndc((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, 1, 1);
            glm::vec4 p = inv * ndc;
            const glm::vec3 dir = glm::normalize(glm::vec3(p) / p.w - c.eye);
            const float along = glm::dot(dir, -c.backward());
            const glm::vec3 point = c.eye + dir * (depth / along);
            EXPECT_LE(glm::distance(point, fit.centre), fit.radius * 1.0001f);
        }
    }
}

// A slow drive: 2 cm per frame along the road (and a slight turn). With snapping every frame's
// origin sits at the same fraction of a texel; without, it drifts by the camera's motion.
TEST(ShadowCascades, SnappingMovesTheGridByWholeTexelsOnly) {
    const int mapSize = 2048;
    const glm::vec2 first = originTexel(fitCascade(roadCamera({0, 1.5f, 0}, 0.0f), 1.78f, 0.1f,
                                                   12.0f, kSun, mapSize, sceneBox(), true),
                                        mapSize);
    float largestDrift = 0.0f;
    float unsnappedDrift = 0.0f;
    for (int frame = 1; frame <= 200; ++frame) {
        const Camera c =
            roadCamera({0.001f * float(frame), 1.5f, -0.02f * float(frame)}, 0.01f * float(frame));
        const glm::vec2 t = originTexel(
            fitCascade(c, 1.78f, 0.1f, 12.0f, kSun, mapSize, sceneBox(), true), mapSize);
        const glm::vec2 moved = t - first;
        const glm::vec2 off = glm::abs(moved - glm::round(moved));
        largestDrift = std::max(largestDrift, std::max(off.x, off.y));
        const glm::vec2 u =
            originTexel(fitCascade(c, 1.78f, 0.1f, 12.0f, kSun, mapSize, sceneBox(), false),
                        mapSize) -
            first;
        const glm::vec2 uoff = glm::abs(u - glm::round(u));
        unsnappedDrift = std::max(unsnappedDrift, std::max(uoff.x, uoff.y));
    }
    // Float rounding of a matrix product at ~1000 texels from the centre: well under 1/100.
    EXPECT_LT(largestDrift, 0.01f);
    EXPECT_GT(unsnappedDrift, 0.2f); // the measure can see what snapping removes
}

} // namespace
} // namespace cliphud
