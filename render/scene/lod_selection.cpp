#include "render/scene/lod_selection.h"

#include <algorithm>
#include <cmath>

namespace cliphud {

int LodSelection::levelFor(const LodGroup& group, float coverage) {
    if (group.coverage.empty()) {
        return 0;
    }
    for (std::size_t k = 0; k < group.coverage.size(); ++k) {
        if (coverage >= group.coverage[k]) {
            return int(k);
        }
    }
    // One threshold per level: below the last, nothing; one fewer: the coarsest stays.
    return group.coverage.size() == group.levels.size() ? -1 : int(group.levels.size()) - 1;
}

float LodSelection::coverage(const glm::vec3& viewCentre, float radius,
                             const glm::mat4& projection) {
    const float area = 3.14159265f * radius * radius * std::fabs(projection[0][0]) *
                       std::fabs(projection[1][1]) * 0.25f;
    const bool orthographic = projection[2][3] == 0.0f;
    if (orthographic) {
        return std::min(1.0f, area);
    }
    const float d2 = glm::dot(viewCentre, viewCentre);
    if (d2 <= radius * radius) {
        return 1.0f; // the eye is inside the object's sphere
    }
    return std::min(1.0f, area / d2);
}

void LodSelection::choose(const Scene& scene, const GpuScene& gpu, const glm::mat4& view,
                          const glm::mat4& projection, bool enabled, float scale) {
    const std::size_t groups = scene.lodGroups.size();
    mLevel.assign(groups, 0);
    mInstanceLevel.assign(groups, {});
    mCounts = {};
    if (groups == 0) {
        return;
    }
    // Each object's finest level, over its nodes' world boxes (all its instances).
    std::vector<Bounds> finest(groups);
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        if (node.lodGroup < 0 || node.lodLevel != 0 || node.mesh < 0) {
            continue;
        }
        const std::size_t primitives = scene.meshes[std::size_t(node.mesh)].primitives.size();
        for (std::size_t p = 0; p < primitives; ++p) {
            finest[std::size_t(node.lodGroup)].add(scene.primitiveWorldBounds(n, p));
        }
    }
    auto pick = [&](const LodGroup& group, const glm::vec3& centre, float radius) {
        if (!enabled) {
            return 0;
        }
        const glm::vec3 c = glm::vec3(view * glm::vec4(centre, 1.0f));
        const int level = levelFor(group, scale * coverage(c, radius, projection));
        ++mCounts.objects;
        mCounts.coarser += level > 0 ? 1 : 0;
        mCounts.hidden += level < 0 ? 1 : 0;
        return level;
    };
    // Where each node's instances start in GpuScene's order, from one walk over the draws.
    std::vector<int> firstInstance(scene.nodes.size(), -1);
    for (const GpuDraw& d : gpu.draws()) {
        if (d.firstInstance >= 0) {
            firstInstance[std::size_t(d.node)] = d.firstInstance;
        }
    }
    for (std::size_t g = 0; g < groups; ++g) {
        const LodGroup& group = scene.lodGroups[g];
        const Node& root = scene.nodes[std::size_t(group.levels[0])];
        if (root.instances.empty() || root.mesh < 0) {
            mLevel[g] = finest[g].empty ? 0 : pick(group, finest[g].centre(), finest[g].radius());
            continue;
        }
        mLevel[g] = 0; // the finest level's other nodes, if any, follow its first instance
        // Per instance: the finest mesh's box under the root's world and the instance matrix.
        Bounds local;
        for (const Primitive& p : scene.meshes[std::size_t(root.mesh)].primitives) {
            local.add(p.bounds);
        }
        const int first = firstInstance[std::size_t(group.levels[0])];
        if (first < 0 || local.empty) {
            continue;
        }
        std::vector<int>& levels = mInstanceLevel[g];
        levels.resize(root.instances.size(), 0);
        const std::vector<GpuInstance>& all = gpu.instanceData();
        for (std::size_t i = 0; i < levels.size(); ++i) {
            const glm::mat4 m = root.world * all[std::size_t(first) + i].model;
            const glm::vec3 centre = glm::vec3(m * glm::vec4(local.centre(), 1.0f));
            const float stretch =
                std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])),
                          glm::length(glm::vec3(m[2]))});
            levels[i] = pick(group, centre, local.radius() * stretch);
        }
        if (!levels.empty()) {
            mLevel[g] = levels[0];
        }
    }
}

bool LodSelection::drawn(const Scene& scene, int node) const {
    const Node& n = scene.nodes[std::size_t(node)];
    if (n.lodGroup < 0 || std::size_t(n.lodGroup) >= mLevel.size()) {
        return true;
    }
    return mLevel[std::size_t(n.lodGroup)] == n.lodLevel;
}

bool LodSelection::instanceDrawn(const Scene& scene, int node, int index) const {
    const Node& n = scene.nodes[std::size_t(node)];
    if (n.lodGroup < 0 || std::size_t(n.lodGroup) >= mLevel.size()) {
        return true;
    }
    const std::vector<int>& levels = mInstanceLevel[std::size_t(n.lodGroup)];
    if (index < 0 || std::size_t(index) >= levels.size()) {
        return mLevel[std::size_t(n.lodGroup)] == n.lodLevel;
    }
    return levels[std::size_t(index)] == n.lodLevel;
}

} // namespace cliphud
