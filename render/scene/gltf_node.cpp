#include "render/scene/gltf_node.h"

#include "render/scene/gltf_extras.h"
#include "render/scene/gltf_instancing.h"
#include "render/scene/gltf_light.h"
#include "render/scene/gltf_lod.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <limits>
#include <utility>

namespace cliphud::gltf {
namespace {

// Fills the node's TRS (or its matrix), refusing non-finite values.
void readNodeTransform(const ImportContext& ctx, const tinygltf::Node& src,
                       const std::string& where, Node& node) {
    auto finite = [&](const std::vector<double>& v, const char* what) {
        for (double d : v) {
            if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max())) {
                ctx.fail(where + " has a non-finite " + what);
            }
        }
    };
    if (!src.matrix.empty()) {
        if (src.matrix.size() != 16) {
            ctx.fail(where + " has a matrix of " + std::to_string(src.matrix.size()) +
                     " values, expected 16");
        }
        finite(src.matrix, "matrix");
        for (int i = 0; i < 16; ++i) {
            glm::value_ptr(node.local)[i] = float(src.matrix[std::size_t(i)]);
        }
        node.hasMatrix = true;
        return;
    }
    if (!src.translation.empty()) {
        if (src.translation.size() != 3) {
            ctx.fail(where + " has a translation of " + std::to_string(src.translation.size()) +
                     " values, expected 3");
        }
        finite(src.translation, "translation");
        node.translation = glm::vec3(float(src.translation[0]), float(src.translation[1]),
                                     float(src.translation[2]));
    }
    if (!src.rotation.empty()) {
        if (src.rotation.size() != 4) {
            ctx.fail(where + " has a rotation of " + std::to_string(src.rotation.size()) +
                     " values, expected 4");
        }
        finite(src.rotation, "rotation");
        glm::quat q(float(src.rotation[3]), float(src.rotation[0]), float(src.rotation[1]),
                    float(src.rotation[2]));
        float len = glm::length(q);
        if (!(len > 1e-6f) || !std::isfinite(len)) {
            ctx.fail(where + " has a rotation quaternion that cannot be normalised");
        }
        node.rotation = q / len;
    }
    if (!src.scale.empty()) {
        if (src.scale.size() != 3) {
            ctx.fail(where + " has a scale of " + std::to_string(src.scale.size()) +
                     " values, expected 3");
        }
        finite(src.scale, "scale");
        node.scale = glm::vec3(float(src.scale[0]), float(src.scale[1]), float(src.scale[2]));
    }
}

// The nodes to start from: the chosen scene's roots (-1: the default scene, or scene 0), or, in
// a file without scenes, every node that is nobody's child.
std::vector<int> rootNodes(const ImportContext& ctx, const tinygltf::Model& model, int chosen) {
    if (chosen >= 0 && std::size_t(chosen) >= model.scenes.size()) {
        throw NoSuchSceneError(
            ctx.displayName() + ": there is no scene " + std::to_string(chosen) +
            "; the file has " + std::to_string(model.scenes.size()) + " scene" +
            (model.scenes.size() == 1 ? "" : "s") +
            (model.scenes.empty() ? "" : " (0.." + std::to_string(model.scenes.size() - 1) + ")"));
    }
    if (!model.scenes.empty()) {
        int sceneIndex = chosen >= 0 ? chosen : model.defaultScene >= 0 ? model.defaultScene : 0;
        if (std::size_t(sceneIndex) >= model.scenes.size()) {
            ctx.fail("default scene " + std::to_string(sceneIndex) + " does not exist (" +
                     std::to_string(model.scenes.size()) + " scenes)");
        }
        return model.scenes[std::size_t(sceneIndex)].nodes;
    }
    std::vector<char> isChild(model.nodes.size(), 0);
    for (const tinygltf::Node& n : model.nodes) {
        for (int c : n.children) {
            if (c >= 0 && std::size_t(c) < model.nodes.size()) {
                isChild[std::size_t(c)] = 1;
            }
        }
    }
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        if (!isChild[i]) {
            roots.push_back(int(i));
        }
    }
    if (roots.empty() && !model.nodes.empty()) {
        ctx.fail("every node is a child of another: the node graph has a cycle");
    }
    return roots;
}

} // namespace

std::vector<int> importNodes(ImportContext& ctx, const tinygltf::Model& model, int sceneIndex,
                             Scene& scene) {
    std::vector<int> nodeMap(model.nodes.size(), -1);
    std::vector<int> roots = rootNodes(ctx, model, sceneIndex);
    // What the scene reaches through children: an MSFT_lod level must lie outside it.
    std::vector<char> inTree(model.nodes.size(), 0);
    for (std::vector<int> open = roots; !open.empty();) {
        const int n = open.back();
        open.pop_back();
        if (n >= 0 && std::size_t(n) < model.nodes.size() && !inTree[std::size_t(n)]) {
            inTree[std::size_t(n)] = 1;
            const std::vector<int>& children = model.nodes[std::size_t(n)].children;
            open.insert(open.end(), children.begin(), children.end());
        }
    }
    std::vector<char> claimed(model.nodes.size(), 0); // already some object's coarser level
    struct Open {
        int node;   // glTF node
        int parent; // index in scene.nodes
        int lodGroup;
        int lodLevel;
    };
    std::vector<Open> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
        stack.push_back({*it, -1, -1, -1});
    }
    while (!stack.empty()) {
        const Open at = stack.back();
        const int gi = at.node;
        stack.pop_back();
        if (gi < 0 || std::size_t(gi) >= model.nodes.size()) {
            ctx.fail("node " + std::to_string(gi) + " does not exist (" +
                     std::to_string(model.nodes.size()) + " nodes)");
        }
        const tinygltf::Node& src = model.nodes[std::size_t(gi)];
        std::string where = describe("node", std::size_t(gi), src.name);
        if (nodeMap[std::size_t(gi)] >= 0) {
            ctx.fail(where + " is reached twice: the node graph has a cycle or a shared child");
        }
        Node node;
        node.name = src.name;
        node.parent = at.parent;
        node.lodGroup = at.lodGroup;
        node.lodLevel = at.lodLevel;
        readNodeTransform(ctx, src, where, node);
        if (src.mesh < -1 || src.mesh >= int(model.meshes.size())) {
            ctx.fail(where + " refers to missing mesh " + std::to_string(src.mesh));
        }
        node.mesh = src.mesh;
        node.instances = importInstances(ctx, model, src, where);
        if (src.camera < -1 || src.camera >= int(model.cameras.size())) {
            ctx.fail(where + " refers to missing camera " + std::to_string(src.camera));
        }
        node.camera = src.camera;
        node.light = nodeLight(ctx, model, src, std::size_t(gi));
        if (src.skin < -1 || src.skin >= int(model.skins.size())) {
            ctx.fail(where + " refers to missing skin " + std::to_string(src.skin));
        }
        node.skin = src.skin;
        readNodeExtras(ctx, src.extras_json_string, std::size_t(gi), node);
        if (at.lodLevel > 0) {
            // A coarser level stands in for the finest level's geometry only: the object's
            // lights, cameras and tracking are the finest level's, or they would double.
            node.light = -1;
            node.camera = -1;
            node.track.reset();
        }

        int self = int(scene.nodes.size());
        nodeMap[std::size_t(gi)] = self;
        if (node.camera >= 0 && scene.cameras[std::size_t(node.camera)].node < 0) {
            scene.cameras[std::size_t(node.camera)].node = self;
        }
        if (node.light >= 0 && scene.lights[std::size_t(node.light)].node < 0) {
            scene.lights[std::size_t(node.light)].node = self;
        }
        if (at.lodGroup >= 0 && at.lodLevel > 0 &&
            scene.lodGroups[std::size_t(at.lodGroup)].levels[std::size_t(at.lodLevel)] == -2) {
            scene.lodGroups[std::size_t(at.lodGroup)].levels[std::size_t(at.lodLevel)] = self;
        }
        LodLinks lod = readLodLinks(ctx, model, src, where);
        if (!lod.ids.empty()) {
            // Every node of the coarser levels, their children too, must be outside the scene,
            // outside other objects' levels, and in one level once; else the finest alone.
            bool usable = at.lodGroup < 0;
            std::string problem = "lies inside another object's level of detail";
            std::vector<int> members;
            std::vector<char> seen(model.nodes.size(), 0);
            for (std::size_t k = 0; usable && k < lod.ids.size(); ++k) {
                for (std::vector<int> open{lod.ids[k]}; usable && !open.empty();) {
                    const int n = open.back();
                    open.pop_back();
                    if (n < 0 || std::size_t(n) >= model.nodes.size()) {
                        continue; // a missing child: the import of that level says so
                    }
                    if (inTree[std::size_t(n)] || claimed[std::size_t(n)]) {
                        usable = false;
                        problem = "has a level that is also part of the scene or of another object";
                    } else if (seen[std::size_t(n)]) {
                        usable = false;
                        problem = "reaches one node twice through its levels";
                    } else {
                        seen[std::size_t(n)] = 1;
                        members.push_back(n);
                        const std::vector<int>& children = model.nodes[std::size_t(n)].children;
                        open.insert(open.end(), children.begin(), children.end());
                    }
                }
            }
            if (!usable) {
                ctx.warnOnce("lod-levels", where + " has MSFT_lod but " + problem +
                                               "; it is drawn at its finest level");
            } else {
                const int group = int(scene.lodGroups.size());
                LodGroup g;
                g.levels.assign(lod.ids.size() + 1, -2); // -2: filled when the level is reached
                g.levels[0] = self;
                g.coverage = std::move(lod.coverage);
                scene.lodGroups.push_back(std::move(g));
                node.lodGroup = group;
                node.lodLevel = 0;
                for (int n : members) {
                    claimed[std::size_t(n)] = 1;
                }
                // Coarser levels stand where this node stands: under its parent.
                for (std::size_t k = lod.ids.size(); k-- > 0;) {
                    stack.push_back({lod.ids[k], at.parent, group, int(k + 1)});
                }
            }
        }
        const int childGroup = node.lodGroup;
        const int childLevel = node.lodLevel;
        scene.nodes.push_back(std::move(node));
        for (auto c = src.children.rbegin(); c != src.children.rend(); ++c) {
            stack.push_back({*c, self, childGroup, childLevel});
        }
    }
    finishLodGroups(ctx, scene);
    return nodeMap;
}

void listScenes(const tinygltf::Model& model, int chosen, Scene& scene) {
    scene.fileScenes.clear();
    for (const tinygltf::Scene& src : model.scenes) {
        // Reached nodes, each once: a shared child or a cycle in a scene not shown is that
        // scene's problem, found when it is chosen; here it must only not loop.
        std::vector<char> seen(model.nodes.size(), 0);
        std::vector<int> stack(src.nodes.rbegin(), src.nodes.rend());
        SceneEntry entry;
        entry.name = src.name;
        while (!stack.empty()) {
            int n = stack.back();
            stack.pop_back();
            if (n < 0 || std::size_t(n) >= model.nodes.size() || seen[std::size_t(n)]) {
                continue;
            }
            seen[std::size_t(n)] = 1;
            ++entry.nodes;
            for (int c : model.nodes[std::size_t(n)].children) {
                stack.push_back(c);
            }
        }
        scene.fileScenes.push_back(std::move(entry));
    }
    scene.defaultFileScene =
        model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size()
            ? model.defaultScene
            : -1;
    scene.fileScene = model.scenes.empty()          ? -1
                      : chosen >= 0                 ? chosen
                      : scene.defaultFileScene >= 0 ? scene.defaultFileScene
                                                    : 0;
}

} // namespace cliphud::gltf
