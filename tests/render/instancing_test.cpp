// EXT_mesh_gpu_instancing: the extension's TRANSLATION, ROTATION and SCALE become one matrix per
// instance (T * R * S, as a node's TRS), malformed ones give one line naming the node; the mesh
// is drawn once per instance at node world * instance, a mirrored instance with its own front
// face; bounds, culling, triangle counts and the stats see every instance; a scene without
// instances has no instance buffer.

#include "render/log.h"
#include "render/scene/gltf_import.h"
#include "render/scene/gpu_scene.h"
#include "tests/support/log_capture.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

using nlohmann::json;

constexpr int kUnsignedByte = 5121;
constexpr int kShort = 5122;

GltfSource sourceOf(const json& doc, const std::string& name) {
    GltfSource s;
    s.displayName = name;
    const std::string text = doc.dump();
    s.bytes.assign(text.begin(), text.end());
    return s;
}

std::string importError(const json& doc) {
    try {
        importGltf(sourceOf(doc, "instances.gltf"));
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "import succeeded";
    return {};
}

// One triangle mesh on node 0 ("trees") with EXT_mesh_gpu_instancing `attributes`.
json instancedDoc(GltfBuilder& b, const json& attributes) {
    int pos = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    int mesh = b.addMesh({{"attributes", {{"POSITION", pos}}}});
    b.addRootNode({{"name", "trees"},
                   {"mesh", mesh},
                   {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", attributes}}}}}});
    b.doc()["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
    b.doc()["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
    return b.gltf();
}

void expectNear(const glm::mat4& a, const glm::mat4& b, float tolerance = 1e-5f) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << " row " << r;
        }
    }
}

glm::mat4 trs(const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

void expectOneLineNaming(const std::string& message, const std::string& what) {
    EXPECT_EQ(message.rfind("instances.gltf: ", 0), 0u) << message;
    EXPECT_NE(message.find("node 0 'trees'"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(InstancingImport, EachInstanceIsTranslationRotationScale) {
    LogCapture log;
    GltfBuilder b;
    const glm::quat quarter = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    int t = b.addFloats({1, 2, 3, -4, 0, 0}, "VEC3");
    int r = b.addFloats({0, 0, 0, 1, quarter.x, quarter.y, quarter.z, quarter.w}, "VEC4");
    int s = b.addFloats({1, 1, 1, 2, 3, 4}, "VEC3");
    Scene scene = importGltf(
        sourceOf(instancedDoc(b, {{"TRANSLATION", t}, {"ROTATION", r}, {"SCALE", s}, {"_ID", t}}),
                 "instances.gltf"));
    ASSERT_EQ(scene.nodes.size(), 1u);
    const Node& node = scene.nodes[0];
    ASSERT_EQ(node.instances.size(), 2u);
    expectNear(node.instances[0], glm::translate(glm::mat4(1.0f), {1, 2, 3}));
    expectNear(node.instances[1], trs({-4, 0, 0}, quarter, {2, 3, 4}));
    EXPECT_EQ(scene.instancedNodeCount(), 1u);
    EXPECT_EQ(scene.instanceCount(), 2u);
    EXPECT_EQ(scene.triangleCount(), 2u); // one triangle, twice
    // The extension is honoured: no "ignored extensions" warning, and required is accepted.
    EXPECT_TRUE(log.warnings.empty()) << log.warnings[0];
}

TEST(InstancingImport, MissingAttributesAreTheIdentity) {
    GltfBuilder b;
    int s = b.addFloats({2, 2, 2, 1, 1, -1}, "VEC3");
    Scene scene = importGltf(sourceOf(instancedDoc(b, {{"SCALE", s}}), "instances.gltf"));
    ASSERT_EQ(scene.nodes[0].instances.size(), 2u);
    expectNear(scene.nodes[0].instances[0], glm::scale(glm::mat4(1.0f), {2, 2, 2}));
    expectNear(scene.nodes[0].instances[1], glm::scale(glm::mat4(1.0f), {1, 1, -1}));
}

TEST(InstancingImport, NormalisedShortRotationsAreNormalisedQuaternions) {
    GltfBuilder b;
    // A half turn about y, (0, 1, 0, 0), and a quarter turn about x at 32767 * sin(45 deg).
    const std::vector<std::int16_t> q = {0, 32767, 0, 0, 23170, 0, 0, 23170};
    int r = b.addAccessor(q.data(), q.size() * 2, kShort, "VEC4", 2, true);
    Scene scene = importGltf(sourceOf(instancedDoc(b, {{"ROTATION", r}}), "instances.gltf"));
    ASSERT_EQ(scene.nodes[0].instances.size(), 2u);
    expectNear(scene.nodes[0].instances[0],
               glm::mat4_cast(glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0))));
    expectNear(scene.nodes[0].instances[1],
               glm::mat4_cast(glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0))), 1e-4f);
}

TEST(InstancingImport, BoundsCoverEveryInstanceUnderTheNode) {
    GltfBuilder b;
    int t = b.addFloats({0, 0, 0, 10, 0, 0, 0, 0, -5}, "VEC3");
    json doc = instancedDoc(b, {{"TRANSLATION", t}});
    doc["nodes"][0]["translation"] = {0, 1, 0};
    Scene scene = importGltf(sourceOf(doc, "instances.gltf"));
    const Bounds bounds = scene.bounds();
    // The triangle spans (0..1, 0..1, 0) in its own space; instances move it to x 10, z -5; the
    // node lifts all of them by 1.
    EXPECT_FLOAT_EQ(bounds.min.x, 0.0f);
    EXPECT_FLOAT_EQ(bounds.max.x, 11.0f);
    EXPECT_FLOAT_EQ(bounds.min.y, 1.0f);
    EXPECT_FLOAT_EQ(bounds.max.y, 2.0f);
    EXPECT_FLOAT_EQ(bounds.min.z, -5.0f);
    EXPECT_FLOAT_EQ(bounds.max.z, 0.0f);
}

TEST(InstancingImport, CountsThatDifferAreAnError) {
    GltfBuilder b;
    int t = b.addFloats({0, 0, 0, 1, 0, 0, 2, 0, 0}, "VEC3");
    int s = b.addFloats({1, 1, 1, 1, 1, 1}, "VEC3");
    const std::string e = importError(instancedDoc(b, {{"TRANSLATION", t}, {"SCALE", s}}));
    expectOneLineNaming(e, "different counts: TRANSLATION 3, SCALE 2");
}

TEST(InstancingImport, WrongTypesAreAnError) {
    {
        GltfBuilder b;
        const std::vector<std::uint8_t> bytes(12, 0);
        int t = b.addAccessor(bytes.data(), bytes.size(), kUnsignedByte, "VEC3", 4, true);
        const std::string e = importError(instancedDoc(b, {{"TRANSLATION", t}}));
        expectOneLineNaming(e, "instance TRANSLATION accessor 0 holds unsigned bytes");
    }
    {
        GltfBuilder b;
        int r = b.addFloats({0, 0, 0, 0, 0, 1}, "VEC3");
        const std::string e = importError(instancedDoc(b, {{"ROTATION", r}}));
        expectOneLineNaming(e, "instance ROTATION accessor 0 has 3 components per element");
    }
    {
        GltfBuilder b;
        int r = b.addFloats({0, 0, 0, 0}, "VEC4");
        const std::string e = importError(instancedDoc(b, {{"ROTATION", r}}));
        expectOneLineNaming(e, "cannot be normalised");
    }
}

TEST(InstancingImport, BadAccessorsAndAttributesAreAnError) {
    {
        GltfBuilder b;
        const std::string e = importError(instancedDoc(b, {{"TRANSLATION", 42}}));
        expectOneLineNaming(e, "instance TRANSLATION accessor 42 does not exist");
    }
    {
        GltfBuilder b;
        const std::string e = importError(instancedDoc(b, {{"SCALE", "big"}}));
        expectOneLineNaming(e, "attribute SCALE that is not an accessor index");
    }
    {
        GltfBuilder b;
        int id = b.addFloats({0, 1}, "SCALAR");
        const std::string e = importError(instancedDoc(b, {{"_ID", id}}));
        expectOneLineNaming(e, "none of TRANSLATION, ROTATION and SCALE");
    }
    {
        GltfBuilder b;
        json doc = instancedDoc(b, json::object());
        doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"] = {{"attributes", 3}};
        expectOneLineNaming(importError(doc), "without an attributes object");
    }
}

TEST(InstancingImport, WithoutAMeshItIsIgnoredWithAWarning) {
    LogCapture log;
    GltfBuilder b;
    int t = b.addFloats({0, 0, 0}, "VEC3");
    json doc = instancedDoc(b, {{"TRANSLATION", t}});
    doc["nodes"][0].erase("mesh");
    Scene scene = importGltf(sourceOf(doc, "instances.gltf"));
    EXPECT_TRUE(scene.nodes[0].instances.empty());
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("node 0 'trees' has EXT_mesh_gpu_instancing but no mesh"),
              std::string::npos)
        << log.warnings[0];
}

// --- Drawing -------------------------------------------------------------------------------

class Instancing : public GlTest {};

constexpr int kSize = 64;

// The forward pass's HDR colour of `scene` seen from (0, 0, 3) toward the origin, and where a
// world point lands on it.
struct Frame {
    std::vector<float> pixels;
    glm::mat4 viewProj{1.0f};
    FrameStats stats;

    glm::vec3 at(const glm::vec3& world) const {
        const glm::vec4 clip = viewProj * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        const int x = int((ndc.x * 0.5f + 0.5f) * float(kSize));
        const int y = int((ndc.y * 0.5f + 0.5f) * float(kSize));
        const std::size_t i = (std::size_t(y) * std::size_t(kSize) + std::size_t(x)) * 4;
        return pixels.size() > i + 3 ? glm::vec3(pixels[i], pixels[i + 1], pixels[i + 2])
                                     : glm::vec3(-1.0f);
    }
};

Frame render(Scene scene, bool culling = true) {
    sharedContext().resize(kSize, kSize);
    auto session = testSession(std::move(scene));
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    Settings s;
    s.set("render.culling", culling ? "true" : "false");
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    return {rb["hdr colour"], c.projection(1.0f) * c.view(), session->stats()};
}

float difference(const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max(d.x, std::max(d.y, d.z));
}

// The quad (gl_test.h) shrunk to 0.5 x 0.5 by each instance and moved to x = -1, 0, 1; the
// instance at `mirroredAt` (if any) also scaled by `mirror`.
Scene threeQuads(int mirroredAt = -1, const glm::vec3& mirror = glm::vec3(1.0f)) {
    Scene s = quadScene();
    for (int i = 0; i < 3; ++i) {
        glm::vec3 scale(0.25f);
        if (i == mirroredAt) {
            scale *= mirror;
        }
        s.nodes[0].instances.push_back(glm::translate(glm::mat4(1.0f), {float(i - 1), 0, 0}) *
                                       glm::scale(glm::mat4(1.0f), scale));
    }
    s.updateInstanceBounds();
    return s;
}

// The 0.5 x 0.5 quad on a node of its own at x.
Scene quadAt(float x) {
    Scene s = quadScene(glm::vec3(0.25f));
    s.nodes[0].translation = {x, 0.0f, 0.0f};
    s.updateWorldTransforms();
    return s;
}

TEST_F(Instancing, ThreeInstancesCoverThreeSpotsAndNothingBetween) {
    const Frame plain = render(quadAt(0.0f));
    const Frame three = render(threeQuads());
    const glm::vec3 sky = plain.at({0.5f, 0, 0});
    ASSERT_GT(difference(plain.at({0, 0, 0}), sky), 0.05f) << "the quad must differ from the sky";
    for (float x : {-1.0f, 0.0f, 1.0f}) {
        // Each copy is lit exactly as a plain quad there (same normal, same view of it).
        EXPECT_LT(difference(three.at({x, 0, 0}), render(quadAt(x)).at({x, 0, 0})), 1e-3f)
            << "instance at x " << x;
    }
    for (float x : {-0.5f, 0.5f}) {
        EXPECT_LT(difference(three.at({x, 0, 0}), sky), 1e-3f) << "between instances, x " << x;
    }
    EXPECT_EQ(three.stats.instancesDrawn, 3);
    EXPECT_EQ(three.stats.drawsVisible, 1); // one instanced draw
}

TEST_F(Instancing, MirroredInstanceKeepsItsFrontFace) {
    const Frame plain = render(threeQuads());
    const glm::vec3 sky = plain.at({0.5f, 0, 0});
    // Mirrored in x, the middle copy's front still faces the camera: drawn, lit the same, and
    // its neighbours (the upright draw) are unchanged.
    const Frame mirroredX = render(threeQuads(1, {-1, 1, 1}));
    for (float x : {-1.0f, 0.0f, 1.0f}) {
        EXPECT_LT(difference(mirroredX.at({x, 0, 0}), plain.at({x, 0, 0})), 1e-3f) << x;
    }
    EXPECT_EQ(mirroredX.stats.instancesDrawn, 3);
    // Mirrored in z its front faces away: culled like a mirrored node, the sky shows.
    const Frame mirroredZ = render(threeQuads(1, {1, 1, -1}));
    EXPECT_LT(difference(mirroredZ.at({0, 0, 0}), sky), 1e-3f);
    EXPECT_LT(difference(mirroredZ.at({1, 0, 0}), plain.at({1, 0, 0})), 1e-3f);
}

TEST_F(Instancing, RotationTurnsTheInstance) {
    // A half turn about y shows the single-sided quad's back: not drawn.
    Scene s = threeQuads();
    s.nodes[0].instances[2] =
        s.nodes[0].instances[2] * glm::rotate(glm::mat4(1.0f), glm::radians(180.0f), {0, 1, 0});
    s.updateInstanceBounds();
    const Frame turned = render(std::move(s));
    const Frame plain = render(threeQuads());
    EXPECT_LT(difference(turned.at({1, 0, 0}), plain.at({0.5f, 0, 0})), 1e-3f);
    EXPECT_LT(difference(turned.at({-1, 0, 0}), plain.at({-1, 0, 0})), 1e-3f);
}

TEST_F(Instancing, CullingKeepsANodeWhoseInstancesAreInView) {
    // The node itself is far off to the side; its one instance brings the quad back to the
    // origin. Culled by the node's own box, nothing would be drawn.
    Scene s = quadScene();
    s.nodes[0].translation = {100.0f, 0.0f, 0.0f};
    s.nodes[0].instances = {glm::translate(glm::mat4(1.0f), {-100.0f, 0.0f, 0.0f})};
    s.updateWorldTransforms();
    s.updateInstanceBounds();
    const Frame culled = render(s, true);
    const Frame unculled = render(s, false);
    const Frame plain = render(quadScene());
    EXPECT_LT(difference(culled.at({0, 0, 0}), plain.at({0, 0, 0})), 1e-3f);
    EXPECT_LT(difference(unculled.at({0, 0, 0}), plain.at({0, 0, 0})), 1e-3f);
    EXPECT_EQ(culled.stats.drawsCulled, 0);
}

TEST_F(Instancing, InstancesOutOfViewAreNotDrawnAndTheImageIsTheSame) {
    // 41 quads in a row from x = -20 to 20, every third mirrored in x: the view from (0, 0, 3)
    // sees the few near the middle. Each instance is tested on its own: only those whose box
    // meets the frustum are drawn, upright and mirrored alike, and the image is unchanged.
    Scene s = quadScene();
    for (int i = -20; i <= 20; ++i) {
        const glm::vec3 scale = i % 3 == 0 ? glm::vec3(-0.25f, 0.25f, 0.25f) : glm::vec3(0.25f);
        s.nodes[0].instances.push_back(glm::translate(glm::mat4(1.0f), {float(i), 0, 0}) *
                                       glm::scale(glm::mat4(1.0f), scale));
    }
    s.updateInstanceBounds();
    const Frame culled = render(s, true);
    const Frame all = render(s, false);
    EXPECT_EQ(all.stats.instancesDrawn, 41);
    const Frustum frustum(culled.viewProj);
    int inView = 0;
    for (const glm::mat4& m : s.nodes[0].instances) {
        inView += frustum.intersects(s.meshes[0].primitives[0].bounds.transformed(m)) ? 1 : 0;
    }
    EXPECT_GT(inView, 2);
    EXPECT_LT(inView, 10);
    EXPECT_EQ(culled.stats.instancesDrawn, inView);
    ASSERT_EQ(culled.pixels.size(), all.pixels.size());
    EXPECT_EQ(culled.pixels, all.pixels);
    // A mirrored copy in view (x = 0) is drawn with its own front face, as without culling.
    EXPECT_LT(difference(culled.at({0, 0, 0}), render(quadAt(0.0f)).at({0, 0, 0})), 1e-3f);
}

TEST_F(Instancing, NoInstanceBufferWithoutInstances) {
    {
        const Scene quad = quadScene();
        GpuScene gpu(quad);
        EXPECT_EQ(gpu.instanceBuffer(), 0u);
        EXPECT_EQ(gpu.instanceBytes(), 0u);
        ASSERT_EQ(gpu.draws().size(), 1u);
        EXPECT_EQ(gpu.draws()[0].firstInstance, -1);
    }
    const Frame plain = render(quadScene());
    EXPECT_EQ(plain.stats.instanceBytes, 0u);
    EXPECT_EQ(plain.stats.instancesDrawn, 0);

    const Scene three = threeQuads(2, {-1, 1, 1});
    GpuScene gpu(three);
    EXPECT_NE(gpu.instanceBuffer(), 0u);
    EXPECT_EQ(gpu.instanceBytes(), 3 * sizeof(GpuInstance));
    ASSERT_EQ(gpu.draws().size(), 1u);
    EXPECT_EQ(gpu.draws()[0].firstInstance, 0);
    EXPECT_EQ(gpu.draws()[0].upright, 2);
    EXPECT_EQ(gpu.draws()[0].mirrored, 1);
}

} // namespace
} // namespace cliphud::test
