// Orthographic glTF cameras drawn orthographically (glTF 2.0 section 3.10.3), read back from the
// headless renderer:
//  * the Cameras sample's idea: two equal quads at different depths cover the same area through
//    an orthographic camera and different areas through a perspective one (a file written here,
//    imported as any file is, drawn from its own camera);
//  * shading takes the direction toward the eye as the same at every pixel (parallel rays): a
//    flat polished quad shades uniformly, where in perspective it does not;
//  * SSR reconstructs view positions and rays for parallel view rays: its hits on the road
//    agree with the exact planar reflection (rendered beside it in the same frame).

#include "render/camera.h"
#include "render/scene/road_scenes.h"
#include "render/scene/gltf_import.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

namespace cliphud::test {
namespace {

using nlohmann::json;
using Readback = std::map<std::string, std::vector<float>>;

class OrthographicCamera : public GlTest {};

// Two 2 x 2 m quads facing +Z, red at x = -1.5 (z = 0) and green at x = 1.5 six metres further
// (z = -6), seen from (0, 0, 5) by the file's one camera.
Scene twoQuadsFile(const json& camera) {
    GltfBuilder b;
    const int positions = b.addFloats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
    const int normals = b.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    const int indices = b.addIndices({0, 1, 2, 0, 2, 3});
    auto glowing = [&](float r, float g) {
        return b.add("materials", {{"pbrMetallicRoughness",
                                    {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0.0}}},
                                   {"emissiveFactor", {r, g, 0}}});
    };
    auto quad = [&](int material) {
        return b.addMesh({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}}},
                          {"indices", indices},
                          {"material", material}});
    };
    const int red = quad(glowing(1, 0));
    const int green = quad(glowing(0, 1));
    b.addRootNode({{"mesh", red}, {"translation", {-1.5, 0, 0}}});
    b.addRootNode({{"mesh", green}, {"translation", {1.5, 0, -6}}});
    b.add("cameras", camera);
    b.addRootNode({{"camera", 0}, {"translation", {0, 0, 5}}});
    GltfSource source;
    source.displayName = "two_quads.gltf";
    const std::string text = b.gltf().dump();
    source.bytes.assign(text.begin(), text.end());
    return importGltf(source);
}

struct Coverage {
    int red = 0;
    int green = 0;
};

Coverage coverage(const std::vector<float>& rgba) {
    Coverage c;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
        c.red += rgba[i] > 0.5f && rgba[i + 1] < 0.2f ? 1 : 0;
        c.green += rgba[i + 1] > 0.5f && rgba[i] < 0.2f ? 1 : 0;
    }
    return c;
}

Coverage renderFromItsCamera(Scene scene, int size) {
    sharedContext().resize(size, size);
    auto session = testSession(std::move(scene));
    Settings s;
    Readback rb{{"hdr colour", {}}};
    FrameView view = defaultView(*session, s);
    view.readback = &rb;
    session->draw(view);
    return coverage(rb["hdr colour"]);
}

TEST_F(OrthographicCamera, EqualQuadsCoverEqualAreasOnlyInOrthographic) {
    constexpr int kSize = 96;
    const Scene ortho = twoQuadsFile(
        {{"type", "orthographic"},
         {"orthographic", {{"xmag", 3.0}, {"ymag", 3.0}, {"znear", 0.1}, {"zfar", 50.0}}}});
    ASSERT_TRUE(defaultCamera(ortho).orthographic);
    const Coverage o = renderFromItsCamera(ortho, kSize);
    // 2 m of a 6 m tall view: a third of the image a side, for both.
    const double expected = std::pow(kSize * 2.0 / 6.0, 2.0);
    EXPECT_NEAR(o.red, expected, 0.08 * expected);
    EXPECT_NEAR(o.green, expected, 0.08 * expected);
    EXPECT_LE(std::abs(o.red - o.green), kSize / 8) << o.red << " vs " << o.green;

    const Coverage p = renderFromItsCamera(
        twoQuadsFile({{"type", "perspective"},
                      {"perspective", {{"yfov", 0.9}, {"znear", 0.1}, {"zfar", 50.0}}}}),
        kSize);
    // 5 m against 11 m away: (11 / 5)^2 = 4.8 times the area.
    EXPECT_GT(p.red, 0);
    EXPECT_GT(p.green, 0);
    EXPECT_GT(double(p.red) / double(std::max(p.green, 1)), 3.5) << p.red << " vs " << p.green;
}

TEST_F(OrthographicCamera, AWideViewportWidensTheViewInsteadOfStretchingIt) {
    // xmag 3, ymag 3 on a 2:1 viewport: the view is 12 x 6 m, so the quads stay square.
    sharedContext().resize(128, 64);
    auto session = testSession(twoQuadsFile(
        {{"type", "orthographic"},
         {"orthographic", {{"xmag", 3.0}, {"ymag", 3.0}, {"znear", 0.1}, {"zfar", 50.0}}}}));
    Settings s;
    Readback rb{{"hdr colour", {}}};
    FrameView view = defaultView(*session, s);
    view.readback = &rb;
    session->draw(view);
    const std::vector<float>& px = rb["hdr colour"];
    ASSERT_EQ(px.size(), std::size_t(128 * 64 * 4));
    int minX = 128, maxX = -1, minY = 64, maxY = -1;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 128; ++x) {
            const float* p = &px[(std::size_t(y) * 128 + std::size_t(x)) * 4];
            if (p[0] > 0.5f && p[1] < 0.2f) {
                minX = std::min(minX, x), maxX = std::max(maxX, x);
                minY = std::min(minY, y), maxY = std::max(maxY, y);
            }
        }
    }
    // 2 m at 64 px / 6 m: 21 px wide and tall.
    EXPECT_NEAR(maxX - minX + 1, 21, 2);
    EXPECT_NEAR(maxY - minY + 1, 21, 2);
}

// A flat, polished, grey quad filling the view, lit by the built-in sun and sky.
Scene polishedWall() {
    Material m;
    m.baseColor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    m.metallic = 1.0f;
    m.roughness = 0.4f;
    return quadScene(glm::vec3(20.0f), glm::vec4(1.0f), &m);
}

// Spread of the centre half's colour: max - min of the luminance.
float shadingSpread(const Camera& camera) {
    constexpr int kSize = 48;
    sharedContext().resize(kSize, kSize);
    auto session = testSession(polishedWall());
    Settings s;
    s.set("ssr.enabled", "false");
    Readback rb{{"hdr colour", {}}};
    session->draw({camera, sharedContext().target(), &s.options(), {}, &rb});
    const std::vector<float>& px = rb["hdr colour"];
    float lo = 1e30f, hi = -1e30f;
    for (int y = kSize / 4; y < 3 * kSize / 4; ++y) {
        for (int x = kSize / 4; x < 3 * kSize / 4; ++x) {
            const float* p = &px[(std::size_t(y) * kSize + std::size_t(x)) * 4];
            const float l = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
            lo = std::min(lo, l);
            hi = std::max(hi, l);
        }
    }
    return hi - lo;
}

TEST_F(OrthographicCamera, ParallelRaysShadeAFlatSurfaceUniformly) {
    Camera c;
    c.eye = {2.0f, 1.0f, 6.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    c.zNear = 0.1f;
    c.zFar = 100.0f;
    const float perspective = shadingSpread(c);
    c.orthographic = true;
    c.xmag = c.ymag = 4.0f;
    const float ortho = shadingSpread(c);
    // The eye direction changes across the view in perspective, and with it the specular.
    EXPECT_GT(perspective, 1e-3f);
    EXPECT_LT(ortho, 1e-4f) << "perspective spread " << perspective;
}

// The road scene seen from above the road through an orthographic (or perspective) lens.
struct Agreement {
    int hits = 0;
    int agree = 0;
};

Agreement ssrAgainstPlanar(bool orthographic) {
    constexpr int kW = 256;
    constexpr int kH = 144;
    sharedContext().resize(kW, kH);
    auto session = testSession(wetRoadScene());
    // The driver's view of the road, a little higher; the orthographic one 8 m tall.
    Camera c;
    c.eye = {1.9f, 3.0f, 6.0f};
    c.target = {0.8f, 0.0f, -40.0f};
    c.zNear = 0.5f;
    c.zFar = 400.0f;
    c.fovY = glm::radians(55.0f);
    c.orthographic = orthographic;
    c.xmag = c.ymag = 4.0f;
    Settings s;
    s.set("ssr.method", "hiz");
    s.set("ssr.resolution", "full");
    s.set("ssr.debug", "difference"); // runs the planar reference beside the trace
    Readback rb{{"ssr reflection", {}}, {"planar hdr colour", {}}};
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    const std::vector<float>& traced = rb["ssr reflection"];
    const std::vector<float>& planar = rb["planar hdr colour"];
    Agreement a;
    if (traced.size() != planar.size()) {
        return a;
    }
    for (std::size_t i = 0; i < traced.size(); i += 4) {
        if (traced[i + 3] < 0.5f) {
            continue;
        }
        ++a.hits;
        float diff = 0.0f, level = 0.0f;
        for (int k = 0; k < 3; ++k) {
            diff += std::fabs(traced[i + k] - planar[i + k]);
            level += std::fabs(planar[i + k]);
        }
        a.agree += diff <= 0.1f * level + 0.02f ? 1 : 0;
    }
    return a;
}

TEST_F(OrthographicCamera, SsrHitsAgreeWithThePlanarReflection) {
    const Agreement p = ssrAgainstPlanar(false);
    const Agreement o = ssrAgainstPlanar(true);
    std::printf("hits agreeing with the planar reflection: perspective %d of %d, orthographic %d "
                "of %d\n",
                p.agree, p.hits, o.agree, o.hits);
    ASSERT_GT(p.hits, 800);
    EXPECT_GT(double(p.agree) / p.hits, 0.85);
    // Every ray of the orthographic view grazes the road (4 degrees), where SSR's hits smear
    // at the edges of what they reflect: llvmpipe gives 1384 hits, 68% agreeing. Rays reflected
    // as if from a perspective eye at the view origin (the bug this guards) gave 791 and 56%.
    EXPECT_GT(o.hits, 1000);
    EXPECT_GT(double(o.agree) / std::max(o.hits, 1), 0.62);
}

} // namespace
} // namespace cliphud::test
