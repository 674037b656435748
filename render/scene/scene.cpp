#include "render/scene/scene.h"

namespace cliphud {

void Bounds::add(const glm::vec3& p) {
    if (empty) {
        min = max = p;
        empty = false;
    } else {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
}

void Scene::updateWorldTransforms() {
    for (Node& node : nodes) {
        node.world =
            node.parent >= 0 ? nodes[std::size_t(node.parent)].world * node.local : node.local;
    }
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const Node& node : nodes) {
        if (node.mesh < 0) {
            continue;
        }
        for (const Primitive& prim : meshes[std::size_t(node.mesh)].primitives) {
            for (const Vertex& v : prim.vertices) {
                b.add(glm::vec3(node.world * glm::vec4(v.position, 1.0f)));
            }
        }
    }
    return b;
}

std::size_t Scene::triangleCount() const {
    std::size_t count = 0;
    for (const Node& node : nodes) {
        if (node.mesh < 0) {
            continue;
        }
        for (const Primitive& prim : meshes[std::size_t(node.mesh)].primitives) {
            count += (prim.indices.empty() ? prim.vertices.size() : prim.indices.size()) / 3;
        }
    }
    return count;
}

} // namespace cliphud
