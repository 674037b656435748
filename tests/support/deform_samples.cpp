#include "tests/support/deform_samples.h"

#include "render/scene/gltf_import.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstdint>

namespace cliphud::test {
namespace {

constexpr int kUnsignedByte = 5121;

const std::vector<float> kQuadPositions = {-1, -0.25f, 0, 1, -0.25f, 0, 1, 0.25f, 0, -1, 0.25f, 0};
const std::vector<float> kQuadNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};

std::vector<double> quatAboutZ(float degrees) {
    const double h = double(glm::radians(degrees)) * 0.5;
    return {0.0, 0.0, std::sin(h), std::cos(h)};
}

} // namespace

int addGreenMaterial(GltfBuilder& b) {
    b.doc()["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    return b.add(
        "materials",
        {{"name", "green"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}}},
         {"emissiveFactor", {0, 1, 0}},
         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 20}}}}}});
}

GltfBuilder skinnedQuad(float degrees) {
    GltfBuilder b;
    const int material = addGreenMaterial(b);
    const int pos = b.addFloats(kQuadPositions, "VEC3");
    const int nrm = b.addFloats(kQuadNormals, "VEC3");
    const std::vector<std::uint8_t> joints = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    const int jnt = b.addAccessor(joints.data(), joints.size(), kUnsignedByte, "VEC4", 4);
    const int wgt = b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
    const int idx = b.addIndices({0, 1, 2, 0, 2, 3});
    const int mesh =
        b.addMesh({{"attributes",
                    {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", jnt}, {"WEIGHTS_0", wgt}}},
                   {"indices", idx},
                   {"material", material}});
    // Bind pose: root at the origin, arm at (0.5, 0, 0); inverse bind = inverse of those.
    const int ibm = b.addFloats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,     0, 0, 1, // root
                                 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -0.5f, 0, 0, 1},
                                "MAT4");
    b.doc()["accessors"][std::size_t(ibm)]["type"] = "MAT4";
    b.doc()["accessors"][std::size_t(ibm)]["count"] = 2;
    const int root = b.addRootNode({{"name", "root"}, {"children", {1}}});
    b.add("nodes",
          {{"name", "arm"}, {"translation", {0.5, 0, 0}}, {"rotation", quatAboutZ(degrees)}});
    b.addRootNode({{"name", "quad"}, {"mesh", mesh}, {"skin", 0}, {"translation", {5, 0, 0}}});
    b.add("skins", {{"joints", {root, 1}}, {"inverseBindMatrices", ibm}, {"skeleton", root}});
    return b;
}

GltfBuilder morphedQuad(float nodeWeight) {
    GltfBuilder b;
    const int material = addGreenMaterial(b);
    const int pos = b.addFloats(kQuadPositions, "VEC3");
    const int nrm = b.addFloats(kQuadNormals, "VEC3");
    const int delta = b.addFloats({1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3");
    const int idx = b.addIndices({0, 1, 2, 0, 2, 3});
    const int mesh = b.add("meshes", {{"primitives",
                                       {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}},
                                         {"indices", idx},
                                         {"material", material},
                                         {"targets", {{{"POSITION", delta}}}}}}},
                                      {"weights", {0.0}}});
    b.addRootNode({{"name", "quad"}, {"mesh", mesh}, {"weights", {nodeWeight}}});
    return b;
}

Scene importBuilder(const GltfBuilder& b) {
    GltfSource s;
    s.displayName = "deform.gltf";
    const std::string text = b.gltf().dump();
    s.bytes.assign(text.begin(), text.end());
    return importGltf(s);
}

std::string importError(const GltfBuilder& b) {
    try {
        importBuilder(b);
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "import succeeded";
    return {};
}

void expectOneLine(const std::string& message, const std::string& mentions) {
    EXPECT_EQ(message.rfind("deform.gltf: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(mentions), std::string::npos) << message;
}

nlohmann::json& primitiveOf(GltfBuilder& b) {
    return b.doc()["meshes"][0]["primitives"][0];
}

Scene skinnedStrip(int joints, int targets) {
    Scene scene;
    Skin skin;
    // The chain: node 0 holds the mesh (with a transform skinning must ignore); joints follow,
    // each the child of the one before.
    Node holder;
    holder.name = "holder";
    holder.mesh = 0;
    holder.skin = 0;
    holder.translation = {3.0f, -2.0f, 1.0f};
    holder.scale = glm::vec3(2.0f);
    scene.nodes.push_back(holder);
    for (int j = 0; j < joints; ++j) {
        Node n;
        n.name = "joint " + std::to_string(j);
        n.parent = j == 0 ? -1 : int(scene.nodes.size()) - 1;
        n.translation = {j == 0 ? 0.0f : 0.1f, 0.0f, 0.0f};
        n.rotation = glm::angleAxis(glm::radians(1.0f + 0.01f * float(j % 7)), glm::vec3(0, 0, 1));
        skin.joints.push_back(int(scene.nodes.size()));
        // Bind pose: a straight chain along x.
        skin.inverseBind.push_back(
            glm::translate(glm::mat4(1.0f), glm::vec3(-0.1f * float(j), 0.0f, 0.0f)));
        scene.nodes.push_back(n);
    }
    scene.skins.push_back(skin);

    Primitive p;
    p.skinSets = 2;
    for (int j = 0; j < joints; ++j) {
        for (int side = 0; side < 2; ++side) {
            Vertex v;
            v.position = {0.1f * float(j), side == 0 ? -0.05f : 0.05f, 0.01f * float(j % 3)};
            v.normal = glm::normalize(glm::vec3(0.1f * float(side), 0.2f, 1.0f));
            v.tangent = glm::vec4(1.0f, 0.1f * float(j % 5), 0.0f, side == 0 ? 1.0f : -1.0f);
            p.vertices.push_back(v);
            const auto at = [&](int k) {
                return std::uint32_t(std::min(std::max(k, 0), joints - 1));
            };
            JointInfluence a;
            a.joints = {at(j), at(j - 1), at(j + 1), at(j - 2)};
            a.weights = {0.4f, 0.2f, 0.15f, 0.05f};
            JointInfluence b;
            b.joints = {at(j + 2), at(j - 3), at(j + 3), 0u};
            b.weights = {0.1f, 0.05f, 0.05f, 0.0f};
            p.influences.push_back(a);
            p.influences.push_back(b);
        }
    }
    for (std::size_t i = 0; i + 3 < p.vertices.size(); i += 2) {
        const std::uint32_t k = std::uint32_t(i);
        p.indices.insert(p.indices.end(), {k, k + 1, k + 3, k, k + 3, k + 2});
    }
    p.jointBounds.assign(std::size_t(joints), Bounds());
    for (std::size_t v = 0; v < p.vertices.size(); ++v) {
        for (int s = 0; s < 2; ++s) {
            const JointInfluence& inf = p.influences[v * 2 + std::size_t(s)];
            for (int c = 0; c < 4; ++c) {
                if (inf.weights[c] > 0.0f) {
                    p.jointBounds[inf.joints[c]].add(p.vertices[v].position);
                }
            }
        }
    }
    for (int t = 0; t < targets; ++t) {
        MorphTarget target;
        target.positionDeltas.add(glm::vec3(0.0f));
        for (std::size_t v = 0; v < p.vertices.size(); ++v) {
            const float f = float(t + 1) * 0.001f * float(v % 11);
            target.position.push_back({f, -f, 2.0f * f});
            target.normal.push_back({0.0f, f, -f});
            target.tangent.push_back({f, 0.0f, f});
            target.positionDeltas.add(target.position.back());
        }
        p.targets.push_back(target);
    }
    p.hasTangents = true;
    p.updateBounds();
    Mesh mesh;
    mesh.name = "strip";
    mesh.primitives.push_back(p);
    mesh.weights.assign(std::size_t(targets), 0.0f);
    scene.meshes.push_back(mesh);
    scene.nodes[0].weights.assign(std::size_t(targets), 0.0f);
    for (int t = 0; t < targets; t += 3) {
        scene.nodes[0].weights[std::size_t(t)] = 0.5f - 0.1f * float(t % 4);
    }
    scene.updateWorldTransforms();
    return scene;
}

} // namespace cliphud::test
