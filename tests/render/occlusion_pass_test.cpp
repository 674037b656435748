// The HUD's depth test (overlay-occlusion): a marker behind a building is hidden, one in the open
// is not, an object's own surface does not hide its centre, and the pass runs only when the
// overlay does and overlay.occlusion is not "show".

#include "render/renderer.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"

#include <glm/glm.hpp>

namespace cliphud::test {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;

class OcclusionPassTest : public GlTest {};

OcclusionProbe probeFor(const Camera& cam, const glm::vec3& world, float tolerance) {
    const glm::mat4 viewProj = cam.projection(float(kWidth) / float(kHeight)) * cam.view();
    const glm::vec4 clip = viewProj * glm::vec4(world, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    EXPECT_LT(std::abs(ndc.x), 1.0f);
    EXPECT_LT(std::abs(ndc.y), 1.0f);
    return {{(ndc.x * 0.5f + 0.5f) * kWidth, (0.5f - ndc.y * 0.5f) * kHeight},
            ndc.z * 0.5f + 0.5f,
            tolerance};
}

struct OcclusionRun {
    std::vector<std::uint8_t> results;
    bool ran = false;
};

// Below the HUD on purpose: the pass is fed probes directly, so each case names the pixel and
// depth it asks about (tests/app/hud_render_test.cpp covers the HUD's own probes end to end).
OcclusionRun render(Scene& scene, GpuScene& gpu, const Settings& s,
                    const std::vector<OcclusionProbe>& p) {
    Renderer renderer;
    OcclusionRun run;
    FrameInput in;
    in.scene = &scene;
    in.gpu = &gpu;
    in.camera = defaultCamera(scene);
    in.target = sharedContext().target();
    in.options = &s.options();
    in.trackedObjects = p.size();
    in.overlay = [](const RenderTarget&) {};
    in.occlusionProbes = &p;
    in.occlusionResults = &run.results;
    renderer.render(in);
    for (const PassRecord& r : renderer.stats().passes) {
        run.ran = run.ran || (r.name == "overlay-occlusion" && !r.culled);
    }
    return run;
}

TEST_F(OcclusionPassTest, BehindABuildingIsHiddenInTheOpenIsNot) {
    sharedContext().resize(kWidth, kHeight);
    Scene scene = wetRoadScene();
    GpuScene gpu(scene);
    const Camera cam = defaultCamera(scene);
    // The first roadside block spans x -24..-12, z -30..-10, 6 m high, left of the road.
    const std::vector<OcclusionProbe> probes{
        probeFor(cam, {-30.0f, 2.0f, -35.0f}, 0.5f),  // behind the block
        probeFor(cam, {0.5f, 1.0f, -12.0f}, 0.5f),    // over the open road ahead
        probeFor(cam, {-18.0f, 3.0f, -20.0f}, 16.0f), // the block's own centre, its size
    };
    Settings s;
    OcclusionRun run = render(scene, gpu, s, probes);
    ASSERT_TRUE(run.ran);
    ASSERT_EQ(run.results.size(), 3u);
    EXPECT_EQ(run.results[0], 1) << "behind the building";
    EXPECT_EQ(run.results[1], 0) << "in the open";
    EXPECT_EQ(run.results[2], 0) << "inside its own bounds";
}

TEST_F(OcclusionPassTest, RunsOnlyWhenTheOverlayNeedsIt) {
    sharedContext().resize(kWidth, kHeight);
    Scene scene = wetRoadScene();
    GpuScene gpu(scene);
    const std::vector<OcclusionProbe> probes{
        probeFor(defaultCamera(scene), {-30.0f, 2.0f, -35.0f}, 0.5f)};
    Settings show;
    show.set("overlay.occlusion", "show");
    OcclusionRun shown = render(scene, gpu, show, probes);
    EXPECT_FALSE(shown.ran);
    EXPECT_TRUE(shown.results.empty());
    Settings off;
    off.set("overlay.enabled", "false");
    EXPECT_FALSE(render(scene, gpu, off, probes).ran);
    Settings dim; // the default
    EXPECT_TRUE(render(scene, gpu, dim, probes).ran);
    Settings msaa;
    msaa.set("render.msaa", "4"); // reads the resolved depth then
    OcclusionRun resolved = render(scene, gpu, msaa, probes);
    ASSERT_EQ(resolved.results.size(), 1u);
    EXPECT_EQ(resolved.results[0], 1);
}

} // namespace
} // namespace cliphud::test
