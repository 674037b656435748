// The ray-query reference (render/raycast/triangle_bvh.h) against brute force over every
// triangle, on random soups and on a scene: same answers, nearest hits to float precision, and
// the hard cases one by one (rays along an axis, a ray grazing a shared edge, an empty scene,
// all triangles at one centroid).

#include "render/raycast/shadow_reference.h"
#include "render/raycast/triangle_bvh.h"
#include "tests/support/gl_test.h"

#include <gtest/gtest.h>

#include <random>

namespace cliphud::test {
namespace {

float bruteNearest(const std::vector<BvhTriangle>& tris, glm::vec3 o, glm::vec3 d, float tMin,
                   float tMax) {
    float best = -1.0f;
    for (const BvhTriangle& tri : tris) {
        TriangleBvh one({tri});
        const float t = one.nearest(o, d, tMin, tMax);
        if (t > 0.0f && (best < 0.0f || t < best)) {
            best = t;
        }
    }
    return best;
}

std::vector<BvhTriangle> randomSoup(std::mt19937& rng, int count) {
    std::uniform_real_distribution<float> centre(-10.0f, 10.0f);
    std::uniform_real_distribution<float> offset(-1.0f, 1.0f);
    std::vector<BvhTriangle> tris;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 c(centre(rng), centre(rng), centre(rng));
        tris.push_back({c + glm::vec3(offset(rng), offset(rng), offset(rng)),
                        c + glm::vec3(offset(rng), offset(rng), offset(rng)),
                        c + glm::vec3(offset(rng), offset(rng), offset(rng))});
    }
    return tris;
}

// quadScene's quad in z = 0 (facing +z) scaled by `groundScale`, and a 1 x 1 m one at z = 1.
Scene blockerScene(float groundScale) {
    Scene s = quadScene(glm::vec3(groundScale));
    Node blocker = s.nodes[0];
    blocker.scale = glm::vec3(0.5f);
    blocker.translation = {0.0f, 0.0f, 1.0f};
    s.nodes.push_back(blocker);
    s.updateWorldTransforms();
    return s;
}

TEST(TriangleBvh, AgreesWithBruteForceOnARandomSoup) {
    std::mt19937 rng(7);
    const std::vector<BvhTriangle> tris = randomSoup(rng, 2000);
    TriangleBvh bvh(tris);
    EXPECT_GT(bvh.nodeCount(), 100u);
    std::uniform_real_distribution<float> u(-12.0f, 12.0f);
    int hits = 0;
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 o(u(rng), u(rng), u(rng));
        const glm::vec3 d = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        const float expected = bruteNearest(tris, o, d, 1e-4f, 100.0f);
        const float got = bvh.nearest(o, d, 1e-4f, 100.0f);
        EXPECT_EQ(got > 0.0f, expected > 0.0f) << i;
        if (expected > 0.0f) {
            ++hits;
            EXPECT_NEAR(got, expected, 1e-4f * expected) << i;
        }
        EXPECT_EQ(bvh.occluded(o, d, 1e-4f, 100.0f), expected > 0.0f) << i;
        // A limit short of the nearest hit sees nothing.
        if (expected > 0.01f) {
            EXPECT_FALSE(bvh.occluded(o, d, 1e-4f, expected * 0.999f)) << i;
        }
    }
    EXPECT_GT(hits, 100); // the test saw both answers
    EXPECT_LT(hits, 500);
}

TEST(TriangleBvh, RaysAlongAnAxisAndAcrossASharedEdge) {
    // Two triangles making the unit square in z = 0; rays straight down its diagonal edge and
    // along the axes (zero direction components: infinite slabs).
    std::vector<BvhTriangle> tris = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}},
                                     {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
    TriangleBvh bvh(tris);
    EXPECT_NEAR(bvh.nearest({0.5f, 0.5f, 2.0f}, {0, 0, -1}, 0.0f, 10.0f), 2.0f, 1e-6f);
    EXPECT_NEAR(bvh.nearest({0.25f, 0.75f, -3.0f}, {0, 0, 1}, 0.0f, 10.0f), 3.0f, 1e-6f);
    EXPECT_FALSE(bvh.occluded({1.5f, 0.5f, 2.0f}, {0, 0, -1}, 0.0f, 10.0f));
    EXPECT_FALSE(bvh.occluded({-1.0f, 0.5f, 0.5f}, {1, 0, 0}, 0.0f, 10.0f)); // above the plane
}

TEST(TriangleBvh, EmptyAndDegenerateInputs) {
    TriangleBvh empty({});
    EXPECT_FALSE(empty.occluded({0, 0, 0}, {0, 0, 1}, 0.0f, 1e9f));
    EXPECT_LT(empty.nearest({0, 0, 0}, {0, 0, 1}, 0.0f, 1e9f), 0.0f);
    // Fifty copies of one triangle: every centroid the same, so no split can separate them.
    std::vector<BvhTriangle> same(50, BvhTriangle{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}});
    TriangleBvh stacked(same);
    EXPECT_NEAR(stacked.nearest({0.2f, 0.2f, 0.0f}, {0, 0, 1}, 0.0f, 5.0f), 1.0f, 1e-6f);
}

TEST(TriangleBvh, ASceneBoxShadowsTheGroundBelowItOnly) {

    // own plane here: a smaller quad at z = 1 in front of it occludes the rays toward +z.
    TriangleBvh bvh = TriangleBvh::fromScene(blockerScene(4.0f));
    EXPECT_EQ(bvh.triangleCount(), 4u);
    EXPECT_TRUE(bvh.occluded({0.2f, 0.2f, 0.0f}, {0, 0, 1}, 1e-3f, 100.0f));
    EXPECT_FALSE(bvh.occluded({0.6f, 0.2f, 0.0f}, {0, 0, 1}, 1e-3f, 100.0f));
    // The point's own triangle at t = 0 is not a hit when tMin is above zero.
    EXPECT_FALSE(bvh.occluded({3.0f, 3.0f, 0.0f}, {0, 0, 1}, 1e-3f, 100.0f));
}

} // namespace
} // namespace cliphud::test

namespace cliphud::test {
namespace {

// Where `world` lands in a width x height image from `camera` (row 0 at the bottom).
std::size_t pixelOf(const Camera& camera, int width, int height, glm::vec3 world) {
    const glm::vec4 clip =
        camera.projection(float(width) / float(height)) * camera.view() * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const int x = int((ndc.x * 0.5f + 0.5f) * float(width));
    const int y = int((ndc.y * 0.5f + 0.5f) * float(height));
    return std::size_t(y) * std::size_t(width) + std::size_t(x);
}

TEST(ShadowReference, AnOccluderShadowsTheGroundWhereTheLightSaysAndNowhereElse) {
    // Ground: a 4 x 4 quad in z = 0 facing +z; a 1 x 1 blocker at z = 1; the sun travelling
    // (-0.5, 0, -1), so the blocker's shadow on the ground is x in [-1, 0], |y| <= 0.5, of which
    // the camera at (0, 0, 3) sees x < -0.75 past the blocker's own edge.
    TriangleBvh bvh = TriangleBvh::fromScene(blockerScene(2.0f));
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    ReferenceLight sun;
    sun.direction = {-0.5f, 0.0f, -1.0f};
    const int w = 200, h = 200;
    ReferenceShadows r = referenceShadows(bvh, c, w, h, sun);
    ASSERT_EQ(r.visibility.size(), std::size_t(w * h));
    EXPECT_EQ(r.visibility[pixelOf(c, w, h, {-0.9f, 0.0f, 0.0f})], 0.0f);  // in its shadow
    EXPECT_EQ(r.visibility[pixelOf(c, w, h, {-0.9f, 0.45f, 0.0f})], 0.0f); // near its side edge
    EXPECT_EQ(r.visibility[pixelOf(c, w, h, {-0.9f, 0.6f, 0.0f})], 1.0f);  // past it
    EXPECT_EQ(r.visibility[pixelOf(c, w, h, {0.9f, 0.0f, 0.0f})], 1.0f);   // the lit side
    EXPECT_EQ(r.visibility[pixelOf(c, w, h, {0.0f, 0.0f, 1.0f})], 1.0f);   // the blocker's top
    // The area in shadow, in pixels, is the seen part of the footprint: 0.25 m x 1 m of ground
    // at 3 m, in a 45-degree-ish view: nonzero, and well under the blocker's own.
    int dark = 0;
    for (float v : r.visibility) {
        dark += v == 0.0f;
    }
    EXPECT_GT(dark, 100);
    EXPECT_LT(dark, 2000);
    // A point light 1 m above the blocker: its shadow reaches 2x the blocker's half-width out.
    ReferenceLight spot;
    spot.directional = false;
    spot.position = {0.0f, 0.0f, 2.0f};
    ReferenceShadows rs = referenceShadows(bvh, c, w, h, spot);
    EXPECT_EQ(rs.visibility[pixelOf(c, w, h, {1.5f, 0.0f, 0.0f})], 1.0f);
    EXPECT_EQ(rs.visibility[pixelOf(c, w, h, {0.9f, 0.0f, 0.0f})], 0.0f); // its ray meets it
    EXPECT_EQ(rs.visibility[pixelOf(c, w, h, {0.0f, 0.0f, 1.0f})], 1.0f);
}

} // namespace
} // namespace cliphud::test
