// Clustered light culling (render/lighting/light_clusters.h, the light-cull pass): the CPU
// reference is conservative (every light that reaches a point is in that point's cluster), a
// light outside the view is in no cluster, the GPU cull and the clustered forward pass give
// the plain all-lights loop's image (perspective, orthographic, MSAA, 4,096 lamps), a full
// index list is reported once and grown, ranges are honoured, and the pass and its buffers
// exist only when the scene has enough point and spot lights.

#include "render/gl/readback.h"
#include "render/lighting/light_clusters.h"
#include "render/scene/lamp_road.h"
#include "tests/support/gl_test.h"
#include "tests/support/log_capture.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace cliphud::test {
namespace {

GpuLight sphereLight(const glm::vec3& at, float range, int type = 1) {
    GpuLight g{};
    g.position = glm::vec4(at, float(type));
    g.direction = glm::vec4(0.0f, -1.0f, 0.0f, range);
    g.radiance = glm::vec4(1.0f);
    g.cone = glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
    return g;
}

std::vector<std::uint32_t> everyLight(const std::vector<GpuLight>& lights) {
    std::vector<std::uint32_t> all(lights.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = std::uint32_t(i);
    }
    return all;
}

struct TestView {
    glm::mat4 view, proj;
    bool orthographic;
    glm::ivec2 viewport{320, 180};
};

TestView perspectiveView() {
    return {glm::lookAt(glm::vec3(0, 2, 10), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0)),
            glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 200.0f), false};
}

TestView orthographicView() {
    return {glm::lookAt(glm::vec3(0, 2, 10), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0)),
            glm::ortho(-8.0f, 8.0f, -4.5f, 4.5f, 0.1f, 60.0f), true};
}

// Random points seen by the view (a pixel, a depth), and for each the clusters' answer checked
// against every light that reaches it.
void expectConservative(const TestView& v, float zNear, float zFar, bool mirrored) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<GpuLight> lights;
    for (int i = 0; i < 300; ++i) {
        lights.push_back(sphereLight({u(rng) * 30 - 15, u(rng) * 6 - 1, u(rng) * 40 - 30},
                                     0.2f + u(rng) * 6.0f, 1 + i % 2));
    }
    const glm::mat4 view =
        mirrored ? v.view * glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) : v.view;
    const ClusterGrid grid = clusterGridFor(lights, everyLight(lights), view, v.proj,
                                            v.orthographic, zNear, zFar, kLightClusterGrid);
    const auto lists = assignLights(grid, lights, view);
    const glm::mat4 inverseViewProj = glm::inverse(v.proj * view);
    int reached = 0;
    for (int n = 0; n < 20000; ++n) {
        const glm::vec2 pixel(u(rng) * float(v.viewport.x), u(rng) * float(v.viewport.y));
        const glm::vec2 ndc = pixel / glm::vec2(v.viewport) * 2.0f - 1.0f;
        // A point on that pixel's ray at a random depth of the view volume.
        glm::vec4 p = inverseViewProj * glm::vec4(ndc, u(rng) * 2.0f - 1.0f, 1.0f);
        const glm::vec3 world = glm::vec3(p) / p.w;
        const float depth = -(view * glm::vec4(world, 1.0f)).z;
        const int cluster = clusterOf(grid, pixel, v.viewport, depth);
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const float d = glm::distance(world, glm::vec3(lights[i].position));
            if (d >= lights[i].direction.w) {
                continue;
            }
            ++reached;
            ASSERT_GE(cluster, 0) << "a lit point beyond the last slice";
            const auto& list = lists[std::size_t(cluster)];
            ASSERT_TRUE(std::find(list.begin(), list.end(), int(i)) != list.end())
                << "light " << i << " reaches a point of cluster " << cluster
                << " but is not in it";
        }
    }
    EXPECT_GT(reached, 1000); // the test did test something
}

TEST(LightClusters, EveryLightThatReachesAPointIsInItsCluster) {
    expectConservative(perspectiveView(), 0.1f, 200.0f, false);
    expectConservative(perspectiveView(), 0.1f, 0.0f, false); // infinite far plane
    expectConservative(orthographicView(), 0.1f, 60.0f, false);
    expectConservative(perspectiveView(), 0.1f, 200.0f, true); // the planar pass's mirror
}

TEST(LightClusters, ALightOutsideTheViewIsInNoCluster) {
    const TestView v = perspectiveView();
    std::vector<GpuLight> lights = {sphereLight({0, 2, 20}, 3.0f), // behind the camera
                                    sphereLight({60, 0, 0}, 3.0f), // off to the side
                                    sphereLight({0, 0, 0}, 3.0f)}; // in front
    const ClusterGrid grid = clusterGridFor(lights, everyLight(lights), v.view, v.proj, false, 0.1f,
                                            200.0f, kLightClusterGrid);
    // The CPU's view test already leaves the two outside out.
    EXPECT_EQ(lightsInView(lights, v.proj * v.view, false), std::vector<std::uint32_t>{2});
    int inView = 0;
    for (const auto& list : assignLights(grid, lights, v.view)) {
        for (int i : list) {
            EXPECT_EQ(i, 2) << "light " << i << " is outside the view";
            ++inView;
        }
    }
    EXPECT_GT(inView, 0);
    // The slices end where the last light's reach does, not at the far plane.
    EXPECT_LT(grid.farDepth, 20.0f);
}

TEST(LightClusters, DirectionalLightsAreNotCulled) {
    std::vector<GpuLight> lights = {sphereLight({0, 0, 0}, 0.0f, 0), sphereLight({0, 0, 0}, 1.0f)};
    EXPECT_EQ(cullableLights(lights), 1);
    lights[1].position.w = -1.0f; // unplaced: off
    EXPECT_EQ(cullableLights(lights), 0);
}

// --- On the GPU -------------------------------------------------------------------------

class LightCulling : public GlTest {};

// The lamp road without lamps (the road, its facades, the sun) under `count` random point and
// spot lights.
Scene randomLights(int count, unsigned seed) {
    Scene s = lampRoadScene(0);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < count; ++i) {
        Light l;
        l.type = i % 3 == 0 ? Light::Type::Spot : Light::Type::Point;
        l.colour = {u(rng), u(rng), u(rng)};
        l.intensity = 1.0f + 30.0f * u(rng);
        l.range = i % 5 == 0 ? 0.0f : 0.5f + 8.0f * u(rng); // some from lights.cutoff
        l.outerConeAngle = 0.3f + u(rng);
        Node n;
        n.translation = {u(rng) * 24 - 12, u(rng) * 4, -u(rng) * 60 + 5};
        n.rotation = glm::quat_cast(
            glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f * u(rng)), glm::vec3(1, 0, 0)));
        n.light = int(s.lights.size());
        l.node = int(s.nodes.size());
        s.nodes.push_back(n);
        s.lights.push_back(l);
    }
    s.updateWorldTransforms();
    return s;
}

struct Frame {
    std::vector<float> hdr;
    Image image;
};

Frame draw(FrameSession& session, const Camera& camera, const Settings& settings) {
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session.draw({camera, sharedContext().target(), &settings.options(), {}, &rb});
    RenderTarget t = sharedContext().target();
    return {rb["hdr colour"], gl::readPixels(t.framebuffer, t.width, t.height)};
}

Settings withThreshold(int threshold, int msaa = 1) {
    Settings s;
    s.change([&](Options& o) {
        o.lights.clusterThreshold = threshold;
        o.render.msaa = msaa;
        o.env.source = EnvironmentSource::None; // only the lights: nothing hides a difference
    });
    return s;
}

// Largest |clustered - plain| over the HDR image, relative to the brightest plain pixel; and
// how many pixels the lights light at all.
struct Difference {
    double relative = 0.0;
    int lit = 0;
};

Difference compare(const std::vector<float>& clustered, const std::vector<float>& plain) {
    Difference d;
    double brightest = 0.0;
    for (float v : plain) {
        brightest = std::max(brightest, double(v));
    }
    EXPECT_EQ(clustered.size(), plain.size());
    for (std::size_t i = 0; i < std::min(clustered.size(), plain.size()); ++i) {
        d.relative = std::max(d.relative, std::abs(double(clustered[i]) - plain[i]) / brightest);
        d.lit += (i % 4 != 3 && plain[i] > 0.01f) ? 1 : 0;
    }
    return d;
}

void expectClusteredEqualsPlain(Scene scene, const Camera& camera, int width, int height) {
    sharedContext().resize(width, height);
    auto plainSession = testSession(scene);
    auto clusteredSession = testSession(std::move(scene));
    const Settings plain = withThreshold(1000000);
    const Settings clustered = withThreshold(1);
    const Frame a = draw(*plainSession, camera, plain);
    const Frame b = draw(*clusteredSession, camera, clustered);
    EXPECT_FALSE(plainSession->plan().runs("light-cull"));
    ASSERT_TRUE(clusteredSession->plan().runs("light-cull"));
    const Difference d = compare(b.hdr, a.hdr);
    EXPECT_LT(d.relative, 1e-5);
    EXPECT_GT(d.lit, width * height / 10) << "the lights should light much of the view";
}

TEST_F(LightCulling, ClusteredEqualsThePlainLoop) {
    Camera c = lampRoadCamera(0);
    c.target = c.eye + glm::vec3(0.0f, -0.3f, -1.0f);
    expectClusteredEqualsPlain(randomLights(300, 1), c, 160, 90);
}

TEST_F(LightCulling, ClusteredEqualsThePlainLoopOrthographic) {
    Camera c = lampRoadCamera(0);
    c.orthographic = true;
    c.ymag = 6.0f;
    c.eye = {0.0f, 20.0f, -15.0f};
    c.target = {0.0f, 0.0f, -25.0f};
    c.zNear = 0.5f;
    c.zFar = 100.0f;
    expectClusteredEqualsPlain(randomLights(300, 2), c, 160, 90);
}

TEST_F(LightCulling, ClusteredEqualsThePlainLoopThroughGlass) {
    // Glass facades: the transmission stage draws them with the same clusters (same view).
    sharedContext().resize(96, 54);
    Scene scene = randomLights(200, 5);
    scene.materials[2].transmission.factor = 0.8f;
    auto plainSession = testSession(scene);
    auto clusteredSession = testSession(std::move(scene));
    const Camera c = lampRoadCamera(0);
    const Frame a = draw(*plainSession, c, withThreshold(1000000));
    const Frame b = draw(*clusteredSession, c, withThreshold(1));
    ASSERT_TRUE(clusteredSession->plan().runs("transmission"));
    ASSERT_TRUE(clusteredSession->plan().runs("light-cull"));
    EXPECT_LT(compare(b.hdr, a.hdr).relative, 1e-5);
}

TEST_F(LightCulling, ClusteredEqualsThePlainLoopWithMsaa) {
    sharedContext().resize(96, 54);
    Scene scene = randomLights(200, 3);
    auto plainSession = testSession(scene);
    auto clusteredSession = testSession(std::move(scene));
    Camera c = lampRoadCamera(0);
    const Frame a = draw(*plainSession, c, withThreshold(1000000, 4));
    const Frame b = draw(*clusteredSession, c, withThreshold(1, 4));
    ASSERT_TRUE(clusteredSession->plan().runs("msaa-resolve"));
    ASSERT_TRUE(clusteredSession->plan().runs("light-cull"));
    int worst = 0;
    for (std::size_t i = 0; i < a.image.pixels.size(); ++i) {
        worst = std::max(worst, std::abs(int(a.image.pixels[i]) - int(b.image.pixels[i])));
    }
    EXPECT_LE(worst, 1);
}

TEST_F(LightCulling, TheMirroredViewHasItsOwnClusters) {
    // A mirror-smooth road with the planar reflection: forward-planar shades the scene seen
    // from under the road, with clusters of that view.
    sharedContext().resize(96, 54);
    Scene scene = randomLights(200, 4);
    scene.materials[0].roughness = 0.05f;
    auto plainSession = testSession(scene);
    auto clusteredSession = testSession(std::move(scene));
    auto planar = [](int threshold) {
        Settings s = withThreshold(threshold);
        s.change([](Options& o) { o.ssr.method = SsrMethod::Planar; });
        return s;
    };
    Camera c = lampRoadCamera(0);
    std::map<std::string, std::vector<float>> a{{"planar hdr colour", {}}};
    std::map<std::string, std::vector<float>> b{{"planar hdr colour", {}}};
    const Settings plain = planar(1000000);
    const Settings clustered = planar(1);
    plainSession->draw({c, sharedContext().target(), &plain.options(), {}, &a});
    clusteredSession->draw({c, sharedContext().target(), &clustered.options(), {}, &b});
    ASSERT_TRUE(clusteredSession->plan().runs("forward-planar"));
    ASSERT_TRUE(clusteredSession->plan().runs("light-cull-planar"));
    EXPECT_FALSE(plainSession->plan().runs("light-cull-planar"));
    ASSERT_FALSE(a["planar hdr colour"].empty());
    const Difference d = compare(b["planar hdr colour"], a["planar hdr colour"]);
    EXPECT_LT(d.relative, 1e-5);
    EXPECT_GT(d.lit, 96 * 54 / 10);
}

TEST_F(LightCulling, FourThousandLampsRenderAndLightTheRoad) {
    sharedContext().resize(64, 36);
    Scene road = lampRoadScene(4096);
    ASSERT_EQ(road.lights.size(), 4097u);
    auto clustered = testSession(road);
    auto plain = testSession(lampRoadScene(4096));
    auto dark = testSession(lampRoadScene(0));
    const Camera c = lampRoadCamera(0);
    const Settings on = withThreshold(1);
    draw(*clustered, c, on);
    const Frame b = draw(*clustered, c, on); // the second frame has read the first's counts
    const Frame a = draw(*plain, c, withThreshold(1000000));
    const Frame sunOnly = draw(*dark, c, on);
    EXPECT_EQ(clustered->stats().clusterIndicesDropped, 0u);
    EXPECT_GT(clustered->stats().clusterBufferBytes, 0u);
    EXPECT_LT(compare(b.hdr, a.hdr).relative, 1e-5);
    // The road under the lamps is far brighter than under the sun alone.
    double lamps = 0.0, sun = 0.0;
    for (std::size_t i = 0; i < b.hdr.size(); i += 4) {
        lamps += b.hdr[i + 1];
        sun += sunOnly.hdr[i + 1];
    }
    EXPECT_GT(lamps, 5.0 * sun);
}

TEST_F(LightCulling, AFullIndexListIsReportedOnceAndGrown) {
    // 400 lights around the camera, each reaching every cluster: 400 x 3,456 indices, more than
    // the list starts with.
    sharedContext().resize(64, 36);
    Scene scene = lampRoadScene(0);
    for (int i = 0; i < 400; ++i) {
        Light l;
        l.intensity = 0.01f;
        l.range = 5000.0f;
        Node n;
        n.translation = {float(i % 20) * 0.1f, 3.0f, 10.0f - float(i / 20) * 0.1f};
        n.light = int(scene.lights.size());
        l.node = int(scene.nodes.size());
        scene.nodes.push_back(n);
        scene.lights.push_back(l);
    }
    scene.updateWorldTransforms();
    auto plain = testSession(scene);
    auto clustered = testSession(std::move(scene));
    LogCapture log;
    const Settings on = withThreshold(1);
    const Camera c = lampRoadCamera(0);
    draw(*clustered, c, on); // overflows
    draw(*clustered, c, on); // reads the count back: reports, grows
    EXPECT_GT(clustered->stats().clusterIndicesDropped, 0u);
    const Frame b = draw(*clustered, c, on);
    draw(*clustered, c, on);
    EXPECT_EQ(clustered->stats().clusterIndicesDropped, 0u);
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("light-cull"), std::string::npos);
    const LightClusters* held = clustered->renderer().lightClusters();
    ASSERT_NE(held, nullptr);
    EXPECT_GT(held->indexCapacity(), LightClusters::kInitialIndices);
    const Frame a = draw(*plain, c, withThreshold(1000000));
    EXPECT_LT(compare(b.hdr, a.hdr).relative, 1e-5);
}

TEST_F(LightCulling, APixelBeyondALightsRangeGetsNothingFromIt) {
    // One point light of range 3 at 1 m over the road, looked at from straight above: pixels
    // further than sqrt(3^2 - 1) from its foot are exactly as without it.
    sharedContext().resize(64, 64);
    Scene lit = randomLights(0, 0);
    Light l;
    l.intensity = 50.0f;
    l.range = 3.0f;
    Node n;
    n.translation = {0.0f, 1.0f, -20.0f};
    n.light = int(lit.lights.size());
    l.node = int(lit.nodes.size());
    lit.nodes.push_back(n);
    lit.lights.push_back(l);
    lit.updateWorldTransforms();
    Camera c;
    c.orthographic = true;
    c.ymag = 5.0f;
    c.eye = {0.0f, 10.0f, -20.0f};
    c.target = {0.0f, 0.0f, -20.0f};
    c.up = {0.0f, 0.0f, -1.0f};
    auto withLight = testSession(lit);
    auto without = testSession(randomLights(0, 0));
    const Settings on = withThreshold(1);
    const Frame a = draw(*withLight, c, on);
    const Frame b = draw(*without, c, on);
    ASSERT_TRUE(withLight->plan().runs("light-cull"));
    const float reach = std::sqrt(3.0f * 3.0f - 1.0f);
    int inside = 0, outside = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            // 10 m across 64 pixels, centred on the light's foot.
            const float r = glm::length((glm::vec2(x, y) + 0.5f - 32.0f) * (10.0f / 64.0f));
            const std::size_t i = (std::size_t(y) * 64 + std::size_t(x)) * 4;
            if (r > reach + 0.2f) {
                ++outside;
                EXPECT_EQ(a.hdr[i], b.hdr[i]) << x << "," << y;
            } else if (r < reach - 0.5f) {
                ++inside;
                EXPECT_GT(a.hdr[i], b.hdr[i]) << x << "," << y;
            }
        }
    }
    EXPECT_GT(inside, 100);
    EXPECT_GT(outside, 1000);
}

TEST_F(LightCulling, OnlyAScenesWithEnoughLightsHasThePassAndItsBuffers) {
    sharedContext().resize(32, 18);
    Settings defaults;
    const int threshold = defaults.options().lights.clusterThreshold;
    // Only the sun: no pass, no cluster buffer.
    auto sun = testSession(lampRoadScene(0));
    draw(*sun, lampRoadCamera(0), defaults);
    EXPECT_FALSE(sun->plan().runs("light-cull"));
    EXPECT_NE(sun->plan().reason("light-cull").find("0 point/spot lights"), std::string::npos);
    EXPECT_EQ(sun->renderer().lightClusters(), nullptr);
    EXPECT_EQ(sun->stats().clusterBufferBytes, 0u);
    for (const PassRecord& p : sun->stats().passes) {
        EXPECT_NE(p.name, "light-cull");
    }
    // One lamp short of the threshold: still none; at it: the pass and its buffers.
    auto few = testSession(lampRoadScene(threshold - 1));
    draw(*few, lampRoadCamera(0), defaults);
    EXPECT_FALSE(few->plan().runs("light-cull"));
    auto enough = testSession(lampRoadScene(threshold));
    draw(*enough, lampRoadCamera(0), defaults);
    EXPECT_TRUE(enough->plan().runs("light-cull"));
    EXPECT_NE(enough->renderer().lightClusters(), nullptr);
    EXPECT_GT(enough->stats().clusterBufferBytes, 0u);
    bool ran = false;
    for (const PassRecord& p : enough->stats().passes) {
        ran = ran || (p.name == "light-cull" && !p.culled);
    }
    EXPECT_TRUE(ran);
    // And a scene that drops under it again gives the buffers back.
    Settings high = defaults;
    high.change([&](Options& o) { o.lights.clusterThreshold = threshold + 1; });
    draw(*enough, lampRoadCamera(0), high);
    EXPECT_EQ(enough->renderer().lightClusters(), nullptr);
}

TEST_F(LightCulling, GpuClustersHoldNoLightOutsideTheView) {
    // A lamp far behind the camera and one in front: the cull lists only the one in front.
    sharedContext().resize(64, 36);
    Scene s = lampRoadScene(0);
    for (float z : {40.0f, -10.0f}) {
        Light l;
        l.intensity = 20.0f;
        l.range = 5.0f;
        Node n;
        n.translation = {0.0f, 1.0f, z};
        n.light = int(s.lights.size());
        l.node = int(s.nodes.size());
        s.nodes.push_back(n);
        s.lights.push_back(l);
    }
    s.updateWorldTransforms();
    auto session = testSession(std::move(s));
    draw(*session, lampRoadCamera(0), withThreshold(1));
    const LightClusters* clusters = session->renderer().lightClusters();
    ASSERT_NE(clusters, nullptr);
    std::vector<glm::uvec2> cells;
    std::vector<std::uint32_t> indices;
    clusters->readBack(cells, indices);
    int front = 0;
    for (const glm::uvec2& cell : cells) {
        for (std::uint32_t k = 0; k < cell.y; ++k) {
            const std::uint32_t light = indices[cell.x + k];
            EXPECT_EQ(light, 2u) << "light " << light << " is behind the camera";
            ++front;
        }
    }
    EXPECT_GT(front, 0);
    EXPECT_EQ(indices[0], 0u); // the sun heads the list, for every pixel
}

} // namespace
} // namespace cliphud::test
