// The wet road file (assets/scenes/wet_road.gltf, embedded) against the scene it replaces, the
// road built in code (render/scene/default_scene.cpp): the same nodes, tracked objects,
// materials, traffic, camera, sun and sky, and the same picture. Kept while the code scene
// exists; after it, golden_render_test compares the file with the code scene's reference image
// and road_scenes_test with the numbers this test checked.
//
// Tolerances: the data agree to 1e-5 (the file's camera and sun are a quaternion where the code
// had a matrix and a direction: float rounding); the pictures are rendered by the same driver
// from the same camera, so at most 0.1% of pixels may differ by more than 8 (an edge pixel
// where the rounded camera moves a silhouette), a mean of 0.1 and no channel more than 64.
// The clear-coat paint and glass are ignored by cliphud today and keep the code scene's base
// materials, so they render as it did; once those extensions are drawn this test (or the
// golden) must change with them.

#include "render/frame_plan.h"
#include "render/gl/readback.h"
#include "render/passes/forward_pass.h"
#include "render/scene/animation.h"
#include "render/scene/default_scene.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"
#include "tests/support/image_compare.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, const std::string& what,
                float tolerance = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tolerance) << what;
    EXPECT_NEAR(a.y, b.y, tolerance) << what;
    EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

TEST(RoadSceneEquivalence, WetRoadHoldsWhatTheCodeSceneHeld) {
    Scene code = makeDefaultScene();
    Scene file = wetRoadScene();
    // The file adds one node: the sun's, which KHR_lights_punctual places.
    ASSERT_EQ(file.nodes.size(), code.nodes.size() + 1);
    ASSERT_EQ(file.lights.size(), 1u);
    EXPECT_EQ(file.lights[0].node, int(code.nodes.size()));
    EXPECT_EQ(file.triangleCount(), code.triangleCount());
    EXPECT_EQ(file.animationDuration(), code.animationDuration());
    ASSERT_EQ(file.animations.size(), 1u);
    EXPECT_EQ(file.animations[0].name, "traffic");
    EXPECT_EQ(file.animations[0].channels.size(), code.animations[0].channels.size());

    // Node by node, through the traffic's loop: the same place, the same drawn box, the same
    // track. Names of repeated nodes gained a number ("lamp post 03").
    for (float t : {0.0f, 5.0f, 7.9f, 13.0f, 19.99f}) {
        animateScene(code, t);
        animateScene(file, t);
        expectNear(file.bounds().min, code.bounds().min, "scene bounds min");
        expectNear(file.bounds().max, code.bounds().max, "scene bounds max");
        for (std::size_t i = 0; i < code.nodes.size(); ++i) {
            const Node& c = code.nodes[i];
            const Node& f = file.nodes[i];
            const std::string what =
                "node " + std::to_string(i) + " '" + c.name + "' at " + std::to_string(t) + " s";
            EXPECT_EQ(f.name.substr(0, c.name.size()), c.name) << what;
            for (int column = 0; column < 4; ++column) {
                expectNear(glm::vec3(f.world[column]), glm::vec3(c.world[column]), what);
            }
            ASSERT_EQ(f.mesh < 0, c.mesh < 0) << what;
            if (c.mesh >= 0) {
                Bounds cb, fb;
                const Mesh& cm = code.meshes[std::size_t(c.mesh)];
                const Mesh& fm = file.meshes[std::size_t(f.mesh)];
                for (std::size_t p = 0; p < cm.primitives.size(); ++p) {
                    cb.add(code.primitiveWorldBounds(i, p));
                }
                for (std::size_t p = 0; p < fm.primitives.size(); ++p) {
                    fb.add(file.primitiveWorldBounds(i, p));
                }
                expectNear(fb.min, cb.min, what + " bounds");
                expectNear(fb.max, cb.max, what + " bounds");
            }
            ASSERT_EQ(f.track.has_value(), c.track.has_value()) << what;
            if (c.track) {
                EXPECT_EQ(f.track->label, c.track->label) << what;
                EXPECT_EQ(f.track->kind, c.track->kind) << what;
                EXPECT_EQ(f.track->priority, c.track->priority) << what;
            }
        }
    }

    // Materials keep the code scene's order and base values; the clear coat and glass are
    // additions the renderer does not draw yet.
    ASSERT_EQ(file.materials.size(), code.materials.size());
    for (std::size_t i = 0; i < code.materials.size(); ++i) {
        const Material& c = code.materials[i];
        const Material& f = file.materials[i];
        const std::string what = "material " + c.name;
        EXPECT_EQ(f.baseColor, c.baseColor) << what;
        EXPECT_EQ(f.metallic, c.metallic) << what;
        EXPECT_EQ(f.roughness, c.roughness) << what;
        EXPECT_EQ(f.emissive * f.emissiveStrength, c.emissive * c.emissiveStrength) << what;
        EXPECT_EQ(f.ior, c.ior) << what;
        EXPECT_EQ(f.reflective, c.reflective) << what;
        EXPECT_EQ(f.alphaMode, c.alphaMode) << what;
        EXPECT_EQ(f.doubleSided, c.doubleSided) << what;
    }

    ASSERT_EQ(file.cameras.size(), 1u);
    EXPECT_FLOAT_EQ(file.cameras[0].yfov, code.cameras[0].yfov);
    EXPECT_EQ(file.cameras[0].zNear, code.cameras[0].zNear);
    EXPECT_EQ(file.cameras[0].zFar, code.cameras[0].zFar);
    EXPECT_EQ(file.cameras[0].aspectRatio, code.cameras[0].aspectRatio);
    const Camera cc = defaultCamera(code, 16.0f / 9.0f);
    const Camera fc = defaultCamera(file, 16.0f / 9.0f);
    expectNear(fc.eye, cc.eye, "camera eye");
    expectNear(glm::normalize(fc.target - fc.eye), glm::normalize(cc.target - cc.eye),
               "camera direction");

    const SkyParameters cs = skyParameters(code);
    const SkyParameters fs = skyParameters(file);
    EXPECT_EQ(fs.zenith, cs.zenith);
    EXPECT_EQ(fs.horizon, cs.horizon);
    expectNear(fs.sunDirection, cs.sunDirection, "sun direction");
    EXPECT_EQ(fs.sunRadiance, cs.sunRadiance);
}

class RoadSceneEquivalenceGl : public GlTest {};

Image render(Scene scene, float seconds) {
    EglContext& context = sharedContext();
    context.resize(320, 180);
    auto session = testSession(std::move(scene));
    session->advance(seconds);
    Settings settings;
    session->draw(defaultView(*session, settings));
    RenderTarget t = context.target();
    return gl::readPixels(t.framebuffer, t.width, t.height);
}

TEST_F(RoadSceneEquivalenceGl, WetRoadRendersAsTheCodeScene) {
    for (float t : {0.0f, 7.9f}) {
        ImageDifference d = compareImages(render(makeDefaultScene(), t), render(wetRoadScene(), t));
        EXPECT_TRUE(d.sameSize);
        EXPECT_LE(d.meanChannel, 0.1) << "at " << t << " s";
        EXPECT_LE(d.fractionOver, 0.001) << "at " << t << " s";
        EXPECT_LE(d.maxChannel, 64) << "at " << t << " s";
    }
}

} // namespace
} // namespace cliphud::test
