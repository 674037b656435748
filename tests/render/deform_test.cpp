// Skinning and morphing end to end: joint matrices against a hand computation (a 300-joint
// chain with a skeleton nested in it), conservative bounds that follow the deformed mesh, the
// deform pass's vertices against the CPU reference, where a skinned or morphed quad lands on
// screen (and in the planar reflection), and that a scene without skins or morph targets has
// no deform pass and no deformation buffer.

#include "app/tracking/scene_tracks.h"
#include "render/frame_plan.h"
#include "render/path/scene_camera_path.h"
#include "render/scene/animation.h"
#include "render/scene/deformation.h"
#include "render/scene/road_scenes.h"
#include "tests/support/deform_samples.h"
#include "tests/support/gl_test.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <map>
#include <string>

namespace cliphud::test {
namespace {

// --- joint matrices and bounds (no GL) ------------------------------------------------------

// A chain of `count` joint nodes, each translated by (d, 0, 0) from its parent and turned by
// `theta` about z; joint 0 is a root (or the child of `parent`). Returns the first joint.
int addChain(Scene& s, int count, int parent, double d, double theta) {
    const int first = int(s.nodes.size());
    for (int k = 0; k < count; ++k) {
        Node n;
        n.parent = k == 0 ? parent : int(s.nodes.size()) - 1;
        n.translation = {float(d), 0.0f, 0.0f};
        n.rotation = glm::angleAxis(float(theta), glm::vec3(0, 0, 1));
        s.nodes.push_back(n);
    }
    return first;
}

// Where the chain puts joint k (0-based) when its root's parent is at the origin: the world
// matrix is (T(d) R(theta))^(k+1), so the origin moves by d * sum_i (cos i*theta, sin i*theta)
// and the axes turn by (k+1) * theta; computed here in double, away from glm's float path.
glm::dvec2 chainPosition(int k, double d, double theta) {
    glm::dvec2 p(0.0);
    for (int i = 0; i <= k; ++i) {
        p += d * glm::dvec2(std::cos(i * theta), std::sin(i * theta));
    }
    return p;
}

TEST(Deform, JointMatricesOfA300JointChainWithANestedSkeleton) {
    constexpr int kJoints = 300;
    constexpr double d = 0.05;
    constexpr double theta = 0.01;
    Scene s;
    Node mesh;
    mesh.translation = {9.0f, 9.0f, 9.0f}; // a skinned mesh's own node is not applied
    s.nodes.push_back(mesh);
    const int first = addChain(s, kJoints, -1, d, theta);
    // A second skeleton hangs from joint 150 of the first: 10 joints going up (+y) in steps
    // of 0.1, untwisted.
    constexpr int kHang = 150;
    const int nested = addChain(s, 10, first + kHang, 0.0, 0.0);
    for (int k = 0; k < 10; ++k) {
        s.nodes[std::size_t(nested + k)].translation = {0.0f, 0.1f, 0.0f};
    }
    Skin outer;
    Skin inner;
    for (int k = 0; k < kJoints; ++k) {
        outer.joints.push_back(first + k);
        // Bind pose: the straight chain, joint k at ((k + 1) d, 0, 0).
        outer.inverseBind.push_back(
            glm::translate(glm::mat4(1.0f), glm::vec3(-float((k + 1) * d), 0, 0)));
    }
    for (int k = 0; k < 10; ++k) {
        inner.joints.push_back(nested + k);
        inner.inverseBind.push_back(glm::mat4(1.0f));
    }
    s.skins = {outer, inner};
    s.updateWorldTransforms();

    ASSERT_EQ(s.skins[0].jointMatrices.size(), std::size_t(kJoints));
    for (int k = 0; k < kJoints; ++k) {
        const glm::mat4& m = s.skins[0].jointMatrices[std::size_t(k)];
        // The bind position of joint k goes to where the bent chain has it, and a point 1 m
        // above it turns with the joint.
        const glm::vec3 bind(float((k + 1) * d), 0.0f, 0.0f);
        const glm::dvec2 at = chainPosition(k, d, theta);
        const double turn = (k + 1) * theta;
        const glm::vec3 moved = glm::vec3(m * glm::vec4(bind, 1.0f));
        const glm::vec3 above = glm::vec3(m * glm::vec4(bind + glm::vec3(0, 1, 0), 1.0f));
        EXPECT_NEAR(moved.x, at.x, 1e-4) << "joint " << k;
        EXPECT_NEAR(moved.y, at.y, 1e-4) << "joint " << k;
        EXPECT_NEAR(above.x, at.x - std::sin(turn), 1e-4) << "joint " << k;
        EXPECT_NEAR(above.y, at.y + std::cos(turn), 1e-4) << "joint " << k;
    }
    // The nested skeleton follows joint 150 of the outer one: its joint k's origin is 0.1 (k+1)
    // along joint 150's turned +y.
    const glm::dvec2 hang = chainPosition(kHang, d, theta);
    const double turn = (kHang + 1) * theta;
    for (int k = 0; k < 10; ++k) {
        const glm::vec3 o = glm::vec3(s.skins[1].jointMatrices[std::size_t(k)][3]);
        EXPECT_NEAR(o.x, hang.x - 0.1 * (k + 1) * std::sin(turn), 1e-4) << "nested " << k;
        EXPECT_NEAR(o.y, hang.y + 0.1 * (k + 1) * std::cos(turn), 1e-4) << "nested " << k;
    }
}

TEST(Deform, TheSkinnedMeshNodesOwnTransformIsNotApplied) {
    Scene s = importBuilder(skinnedQuad(90.0f));
    const std::size_t quad = s.nodes.size() - 1;
    ASSERT_EQ(s.nodes[quad].name, "quad");
    // Joint matrix T(0.5) R(90) T(-0.5): (1, 0.25) -> (0.25, 0.5); (-1, -0.25) -> (0.75, -1.5).
    EXPECT_LT(glm::distance(deformVertex(s, quad, 0, 2).position, glm::vec3(0.25f, 0.5f, 0)),
              1e-5f);
    EXPECT_LT(glm::distance(deformVertex(s, quad, 0, 0).position, glm::vec3(0.75f, -1.5f, 0)),
              1e-5f);
    // The normal (+z) is turned about z: still +z.
    EXPECT_LT(glm::distance(deformVertex(s, quad, 0, 0).normal, glm::vec3(0, 0, 1)), 1e-5f);
}

// Every deformed vertex of every drawn primitive lies inside Scene::primitiveWorldBounds.
void expectBoundsHoldEveryVertex(const Scene& s, const std::string& when) {
    for (std::size_t n = 0; n < s.nodes.size(); ++n) {
        if (s.nodes[n].mesh < 0) {
            continue;
        }
        const Mesh& mesh = s.meshes[std::size_t(s.nodes[n].mesh)];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const Bounds b = s.primitiveWorldBounds(n, p);
            ASSERT_FALSE(b.empty);
            for (std::size_t v = 0; v < mesh.primitives[p].vertices.size(); ++v) {
                const glm::vec3 x = deformVertex(s, n, p, v).position;
                glm::vec3 pos = x;
                if (!isSkinned(s.nodes[n], mesh.primitives[p])) {
                    pos = glm::vec3(s.nodes[n].world * glm::vec4(x, 1.0f));
                }
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(pos, b.min - 1e-4f)) &&
                            glm::all(glm::lessThanEqual(pos, b.max + 1e-4f)))
                    << when << ": node " << n << " vertex " << v << " at " << pos.x << " " << pos.y
                    << " " << pos.z << " outside its bounds";
            }
        }
    }
}

TEST(Deform, BoundsFollowTheSkinnedAndMorphedMesh) {
    Scene quad = importBuilder(skinnedQuad(90.0f));
    const Bounds b = quad.primitiveWorldBounds(quad.nodes.size() - 1, 0);
    // Exactly the rotated quad (one joint moves every vertex), not the bind pose at x + 5.
    EXPECT_LT(glm::distance(b.min, glm::vec3(0.25f, -1.5f, 0)), 1e-5f);
    EXPECT_LT(glm::distance(b.max, glm::vec3(0.75f, 0.5f, 0)), 1e-5f);
    EXPECT_LT(glm::distance(quad.bounds().min, b.min), 1e-5f);

    Scene strip = skinnedStrip(300, 12);
    expectBoundsHoldEveryVertex(strip, "at rest");
    // Bend the chain and push the weights past 1 and below 0: still inside.
    for (std::size_t k = 1; k < strip.nodes.size(); ++k) {
        strip.nodes[k].rotation = glm::angleAxis(0.02f * float(k % 5), glm::vec3(0, 1, 1));
    }
    for (std::size_t t = 0; t < strip.nodes[0].weights.size(); ++t) {
        strip.nodes[0].weights[t] = t % 2 ? 1.7f : -0.9f;
    }
    strip.updateWorldTransforms();
    expectBoundsHoldEveryVertex(strip, "bent");

    // A morphed quad at weight 0.5, moved by half its delta (1, 0, 0): conservatively its rest
    // box widened by what the weighted deltas can reach, in its node's space.
    Scene morphed = importBuilder(morphedQuad(0.5f));
    const Bounds m = morphed.primitiveWorldBounds(0, 0);
    EXPECT_LT(glm::distance(m.min, glm::vec3(-1.0f, -0.25f, 0)), 1e-5f);
    EXPECT_LT(glm::distance(m.max, glm::vec3(1.5f, 0.25f, 0)), 1e-5f);
    morphed.nodes[0].weights = {-2.0f};
    morphed.updateWorldTransforms();
    EXPECT_LT(glm::distance(morphed.primitiveWorldBounds(0, 0).min, glm::vec3(-3.0f, -0.25f, 0)),
              1e-5f);
    expectBoundsHoldEveryVertex(morphed, "morphed");
}

TEST(Deform, TrackedBoxesFollowTheSkinnedMesh) {
    GltfBuilder b = skinnedQuad(90.0f);
    b.doc()["nodes"][2]["extras"] = {{"cliphud", {{"track", {{"label", "walker"}}}}}};
    Scene s = importBuilder(b);
    std::vector<TrackedObject> objects = sceneTrackedObjects(s);
    ASSERT_EQ(objects.size(), 1u);
    EXPECT_LT(glm::distance(objects[0].position, glm::vec3(0.5f, -0.5f, 0)), 1e-5f);
    EXPECT_LT(glm::distance(objects[0].halfExtent, glm::vec3(0.25f, 1.0f, 0)), 1e-5f);
}

TEST(Deform, ASceneCameraPathSamplesASkinnedSceneWithoutItsMeshes) {
    // The path samples a copy holding only nodes and animations; its skinned node's mesh and
    // skin are not there, and keeping the deformation current must not reach for them.
    GltfBuilder b = skinnedQuad(0.0f);
    const int camera = b.add(
        "cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}});
    const int node = b.addRootNode({{"name", "cam"}, {"camera", camera}});
    const int in = b.addFloats({0, 1}, "SCALAR");
    const int out = b.addFloats({0, 0, 3, 0, 0, 5}, "VEC3");
    b.add(
        "animations",
        {{"samplers", {{{"input", in}, {"output", out}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}}}});
    Scene s = importBuilder(b);
    std::optional<CameraPath> path = pathFromSceneCamera(s, 0, 10.0);
    ASSERT_TRUE(path.has_value());
    EXPECT_NEAR(path->keys.back().eye.z, 5.0, 1e-6);
}

TEST(Deform, PlanHasADeformPassOnlyForScenesThatDeform) {
    Settings settings;
    const FramePlan plain = planFrame(wetRoadScene(), settings.options(), nullptr, 0);
    EXPECT_FALSE(plain.runs("deform"));
    EXPECT_EQ(plain.reason("deform"), "no skins or morph targets");
    const FramePlan skinned =
        planFrame(importBuilder(skinnedQuad(0.0f)), settings.options(), nullptr, 0);
    EXPECT_TRUE(skinned.runs("deform"));
    EXPECT_EQ(skinned.reason("deform").rfind("1 skinned primitive (4 vertices)", 0), 0u)
        << skinned.reason("deform");
    Scene both = skinnedStrip(8, 3);
    Scene morph = importBuilder(morphedQuad(0.5f));
    both.meshes.push_back(morph.meshes[0]);
    Node n;
    n.mesh = 1;
    n.weights = {0.5f};
    both.nodes.push_back(n);
    both.nodes.push_back(n);
    both.updateWorldTransforms();
    EXPECT_EQ(planFrame(both, settings.options(), nullptr, 0)
                  .reason("deform")
                  .rfind("1 skinned primitive, 2 morphed primitives (24 vertices)", 0),
              0u)
        << planFrame(both, settings.options(), nullptr, 0).reason("deform");
    // A skin on a node whose mesh has no joints moves nothing.
    Scene unskinned = wetRoadScene();
    unskinned.skins.push_back(Skin{});
    unskinned.nodes[0].skin = 0;
    EXPECT_FALSE(planFrame(unskinned, settings.options(), nullptr, 0).runs("deform"));
}

// --- on the GPU ------------------------------------------------------------------------------

class DeformGl : public GlTest {};

// The HDR colour, and the world-space box at z = 0 of the emissive green pixels, seen by a
// 60-degree camera at (0, 0, 3) looking at the origin.
struct Coverage {
    Bounds box;
    glm::vec2 centroid{0.0f}; // of the green pixels, in NDC
    int pixels = 0;
};

Coverage green(const std::vector<float>& px, int size, float halfExtent) {
    Coverage c;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const std::size_t i = (std::size_t(y) * std::size_t(size) + std::size_t(x)) * 4;
            if (px.size() <= i + 2 || !(px[i + 1] > 5.0f && px[i] < 2.0f)) {
                continue;
            }
            const glm::vec2 ndc((float(x) + 0.5f) / float(size) * 2.0f - 1.0f,
                                (float(y) + 0.5f) / float(size) * 2.0f - 1.0f);
            c.box.add(glm::vec3(ndc * halfExtent, 0.0f));
            c.centroid += ndc;
            ++c.pixels;
        }
    }
    if (c.pixels > 0) {
        c.centroid /= float(c.pixels);
    }
    return c;
}

Coverage coverageOf(Scene scene, int size = 96) {
    return green(frontHdrImage(std::move(scene), size), size,
                 3.0f * std::tan(Camera{}.fovY * 0.5f));
}

void expectBox(const Coverage& c, const glm::vec2& min, const glm::vec2& max, float tolerance) {
    ASSERT_GT(c.pixels, 0) << "nothing drawn";
    EXPECT_NEAR(c.box.min.x, min.x, tolerance);
    EXPECT_NEAR(c.box.min.y, min.y, tolerance);
    EXPECT_NEAR(c.box.max.x, max.x, tolerance);
    EXPECT_NEAR(c.box.max.y, max.y, tolerance);
}

TEST_F(DeformGl, SkinnedQuadLandsWhereTheRotatedJointPutsIt) {
    // 96 px over 3.46 m: a pixel is 0.036 m; the box is of pixel centres.
    const float tol = 0.06f;
    expectBox(coverageOf(importBuilder(skinnedQuad(0.0f))), {-1.0f, -0.25f}, {1.0f, 0.25f}, tol);
    expectBox(coverageOf(importBuilder(skinnedQuad(90.0f))), {0.25f, -1.5f}, {0.75f, 0.5f}, tol);
}

TEST_F(DeformGl, TwoSkinsOnOneMeshEachMoveTheirOwnCopy) {
    // The quad's mesh drawn twice, by skin 0 (arm at 0 degrees) and by a second skin whose own
    // arm is turned 90 degrees: both copies show, each where its own skeleton puts it.
    GltfBuilder b = skinnedQuad(0.0f);
    const int root2 = b.addRootNode({{"name", "root2"}, {"children", {4}}});
    b.add("nodes", {{"name", "arm2"},
                    {"translation", {0.5, 0, 0}},
                    {"rotation", {0, 0, std::sqrt(0.5), std::sqrt(0.5)}}});
    b.addRootNode({{"name", "quad2"}, {"mesh", 0}, {"skin", 1}});
    const int ibm = b.doc()["skins"][0]["inverseBindMatrices"].get<int>();
    b.add("skins", {{"joints", {root2, 4}}, {"inverseBindMatrices", ibm}});
    Scene scene = importBuilder(b);
    ASSERT_EQ(scene.skins.size(), 2u);
    // The union of {-1, -0.25}..{1, 0.25} (skin 0) and {0.25, -1.5}..{0.75, 0.5} (skin 1).
    expectBox(coverageOf(std::move(scene)), {-1.0f, -1.5f}, {1.0f, 0.5f}, 0.06f);
}

TEST_F(DeformGl, MorphedQuadAtHalfWeightMovesByHalfItsDelta) {
    const float tol = 0.06f;
    expectBox(coverageOf(importBuilder(morphedQuad(0.0f))), {-1.0f, -0.25f}, {1.0f, 0.25f}, tol);
    expectBox(coverageOf(importBuilder(morphedQuad(0.5f))), {-0.5f, -0.25f}, {1.5f, 0.25f}, tol);
}

TEST_F(DeformGl, AnimatedJointsMoveTheQuadFrameByFrame) {
    // The arm turns from 0 to 90 degrees over 1 s; at 1 s the quad stands upright.
    GltfBuilder b = skinnedQuad(0.0f);
    const int in = b.addFloats({0, 1}, "SCALAR");
    const float h = std::sqrt(0.5f);
    const int out = b.addFloats({0, 0, 0, 1, 0, 0, h, h}, "VEC4");
    b.add("animations",
          {{"samplers", {{{"input", in}, {"output", out}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}});
    const int size = 96;
    sharedContext().resize(size, size);
    auto session = testSession(importBuilder(b));
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    Settings s;
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    const float half = 3.0f * std::tan(c.fovY * 0.5f);
    session->advance(0.0);
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    expectBox(green(rb["hdr colour"], size, half), {-1.0f, -0.25f}, {1.0f, 0.25f}, 0.06f);
    session->advance(0.999);
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    expectBox(green(rb["hdr colour"], size, half), {0.25f, -1.5f}, {0.75f, 0.5f}, 0.06f);
}

TEST_F(DeformGl, TheDeformPassMatchesTheCpuReference) {
    // 300 joints, two sets of four, 12 morph targets of which 4 are weighted.
    Scene scene = skinnedStrip(300, 12);
    for (std::size_t k = 1; k < scene.nodes.size(); ++k) {
        scene.nodes[k].rotation =
            glm::angleAxis(0.03f * float(k % 7), glm::normalize(glm::vec3(1, 2, 3)));
        scene.nodes[k].scale = glm::vec3(1.0f, 1.0f + 0.001f * float(k % 3), 1.0f);
    }
    scene.updateWorldTransforms();
    sharedContext().resize(32, 32);
    auto session = testSession(scene);
    Settings s;
    session->draw(defaultView(*session, s));
    ASSERT_TRUE(session->plan().runs("deform"));
    const GpuDeformation* deformation = session->gpu().deformation();
    ASSERT_NE(deformation, nullptr);
    ASSERT_EQ(deformation->draws().size(), 1u);
    const DeformedDraw& d = deformation->draws()[0];
    std::vector<Vertex> gpu(std::size_t(d.vertexCount));
    glGetNamedBufferSubData(d.output.name(), 0, GLsizeiptr(gpu.size() * sizeof(Vertex)),
                            gpu.data());
    ASSERT_EQ(gpu.size(), 600u);
    float worst = 0.0f;
    for (std::size_t v = 0; v < gpu.size(); ++v) {
        const Vertex cpu = deformVertex(session->scene(), 0, 0, v);
        worst = std::max(worst, glm::distance(cpu.position, gpu[v].position));
        EXPECT_LT(glm::distance(cpu.position, gpu[v].position), 1e-4f) << "vertex " << v;
        EXPECT_LT(glm::distance(cpu.normal, gpu[v].normal), 1e-4f) << "vertex " << v;
        EXPECT_LT(glm::distance(cpu.tangent, gpu[v].tangent), 1e-4f) << "vertex " << v;
        EXPECT_EQ(cpu.uv0, gpu[v].uv0);
        EXPECT_EQ(cpu.colour, gpu[v].colour);
    }
    // The vertices really moved: the strip is bent far from its bind pose.
    EXPECT_GT(
        glm::distance(gpu.back().position, scene.meshes[0].primitives[0].vertices.back().position),
        1.0f);
    RecordProperty("worst position error", std::to_string(worst));
}

TEST_F(DeformGl, ThePlanarReflectionDrawsTheDeformedMesh) {
    // A mirror floor at y = -2 under the skinned quad; ssr.method=planar draws the scene
    // mirrored about it. Turned by the joint, the quad lies right of the centre (x in
    // [0.25, 0.75]); in its bind pose it is centred.
    auto reflectedCentroid = [](float degrees) {
        GltfBuilder b = skinnedQuad(degrees);
        const int mirror =
            b.add("materials",
                  {{"pbrMetallicRoughness", {{"metallicFactor", 1.0}, {"roughnessFactor", 0.02}}}});
        const int pos = b.addFloats({-20, -2, 20, 20, -2, 20, 20, -2, -20, -20, -2, -20}, "VEC3");
        const int idx = b.addIndices({0, 1, 2, 0, 2, 3});
        const int floor = b.addMesh(
            {{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"material", mirror}});
        b.addRootNode({{"name", "floor"}, {"mesh", floor}});
        const int size = 128;
        sharedContext().resize(size, size);
        auto session = testSession(importBuilder(b));
        Camera c;
        c.eye = {0.0f, 0.0f, 8.0f};
        c.target = {0.0f, -2.0f, 0.0f};
        Settings s;
        s.assign("ssr.method=planar");
        std::map<std::string, std::vector<float>> rb{{"planar hdr colour", {}}};
        session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
        EXPECT_TRUE(session->plan().runs("forward-planar"));
        EXPECT_TRUE(session->plan().runs("deform"));
        return green(rb["planar hdr colour"], size, 1.0f);
    };
    const Coverage bind = reflectedCentroid(0.0f);
    const Coverage turned = reflectedCentroid(90.0f);
    ASSERT_GT(bind.pixels, 0);
    ASSERT_GT(turned.pixels, 0);
    EXPECT_LT(std::fabs(bind.centroid.x), 0.02f);
    EXPECT_GT(turned.centroid.x, 0.03f);
    // Mirrored about the floor, the reflection lies below the horizon: in the lower half.
    EXPECT_LT(turned.centroid.y, 0.0f);
}

TEST_F(DeformGl, ASceneWithoutSkinsOrMorphsHasNoDeformPassOrBuffer) {
    sharedContext().resize(96, 54);
    auto plain = testSession(wetRoadScene());
    Settings s;
    plain->draw(defaultView(*plain, s));
    EXPECT_EQ(plain->gpu().deformation(), nullptr);
    for (const PassRecord& p : plain->stats().passes) {
        EXPECT_NE(p.name, "deform");
    }
    EXPECT_EQ(plain->stats().deformedVertices, 0u);
    EXPECT_EQ(plain->stats().deformBufferBytes, 0u);

    // A skinned one runs exactly what it plans, the deform pass first, and reports its work.
    auto skinned = testSession(skinnedStrip(40, 5));
    for (int frame = 0; frame < 2; ++frame) {
        skinned->draw(defaultView(*skinned, s));
        std::vector<std::string> planned, ran;
        for (const PassDecision& d : skinned->plan().decisions) {
            if (d.runs) {
                planned.push_back(d.pass);
            }
        }
        for (const PassRecord& p : skinned->stats().passes) {
            if (!p.culled) {
                ran.push_back(p.name);
            }
        }
        EXPECT_EQ(ran, planned);
        ASSERT_FALSE(ran.empty());
        EXPECT_EQ(ran.front(), "deform");
    }
    EXPECT_EQ(skinned->stats().deformedDraws, 1);
    EXPECT_EQ(skinned->stats().deformedVertices, 80u);
    EXPECT_GT(skinned->stats().deformBufferBytes, 80u * sizeof(Vertex));
}

} // namespace
} // namespace cliphud::test
