#include "render/scene/scene.h"

#include "render/scene/deformation.h"

#include <algorithm>
#include <cmath>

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

void Bounds::add(const Bounds& b) {
    if (!b.empty) {
        add(b.min);
        add(b.max);
    }
}

Bounds Bounds::transformed(const glm::mat4& m) const {
    Bounds out;
    if (empty) {
        return out;
    }
    for (int i = 0; i < 8; ++i) {
        glm::vec3 corner{(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
        out.add(glm::vec3(m * glm::vec4(corner, 1.0f)));
    }
    return out;
}

glm::mat3 TextureRef::uvTransform() const {
    float c = std::cos(rotation);
    float s = std::sin(rotation);
    glm::mat3 translation(1.0f);
    translation[2] = glm::vec3(offset, 1.0f);
    glm::mat3 rotate(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
    glm::mat3 scaling(scale.x, 0.0f, 0.0f, 0.0f, scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
    return translation * rotate * scaling;
}

void Primitive::updateBounds() {
    bounds = Bounds();
    for (const Vertex& v : vertices) {
        bounds.add(v.position);
    }
}

void Scene::updateWorldTransforms() {
    for (Node& node : nodes) {
        if (!node.hasMatrix) {
            node.local = glm::mat4(1.0f);
            node.local[3] = glm::vec4(node.translation, 1.0f);
            node.local = node.local * glm::mat4_cast(node.rotation);
            node.local[0] *= node.scale.x;
            node.local[1] *= node.scale.y;
            node.local[2] *= node.scale.z;
        }
        node.world =
            node.parent >= 0 ? nodes[std::size_t(node.parent)].world * node.local : node.local;
    }
    updateDeformation(*this);
}

namespace {

Bounds overInstances(const Bounds& local, const std::vector<glm::mat4>& instances) {
    Bounds b;
    for (const glm::mat4& m : instances) {
        b.add(local.transformed(m));
    }
    return b;
}

} // namespace

void Scene::updateInstanceBounds() {
    for (Node& node : nodes) {
        node.instanceBounds.clear();
        if (node.mesh < 0 || node.instances.empty()) {
            continue;
        }
        for (const Primitive& prim : meshes[std::size_t(node.mesh)].primitives) {
            node.instanceBounds.push_back(overInstances(prim.bounds, node.instances));
        }
    }
}

Bounds Scene::primitiveBounds(const Node& node, std::size_t p) const {
    const Primitive& prim = meshes[std::size_t(node.mesh)].primitives[p];
    if (node.instances.empty()) {
        return prim.bounds;
    }
    // A scene built in code may not have filled the cache: correct, only slower.
    return p < node.instanceBounds.size() ? node.instanceBounds[p]
                                          : overInstances(prim.bounds, node.instances);
}

Bounds Scene::primitiveWorldBounds(std::size_t node, std::size_t p) const {
    const Node& n = nodes[node];
    if (p < n.deformedBounds.size()) {
        return n.deformedBounds[p];
    }
    return primitiveBounds(n, p).transformed(n.world);
}

Bounds Scene::bounds() const {
    Bounds b;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        if (nodes[n].mesh < 0) {
            continue;
        }
        for (std::size_t p = 0; p < meshes[std::size_t(nodes[n].mesh)].primitives.size(); ++p) {
            b.add(primitiveWorldBounds(n, p));
        }
    }
    return b;
}

std::size_t Scene::triangleCount() const {
    std::size_t count = 0;
    for (const Node& node : nodes) {
        if (node.mesh < 0 || node.lodLevel > 0) {
            continue;
        }
        const std::size_t copies = node.instances.empty() ? 1 : node.instances.size();
        for (const Primitive& prim : meshes[std::size_t(node.mesh)].primitives) {
            if (prim.mode == PrimitiveMode::Triangles) {
                count += copies *
                         ((prim.indices.empty() ? prim.vertices.size() : prim.indices.size()) / 3);
            }
        }
    }
    return count;
}

std::size_t Scene::instancedNodeCount() const {
    return std::size_t(std::count_if(nodes.begin(), nodes.end(), [](const Node& n) {
        return n.mesh >= 0 && !n.instances.empty() && n.lodLevel <= 0;
    }));
}

std::size_t Scene::instanceCount() const {
    std::size_t count = 0;
    for (const Node& n : nodes) {
        count += n.mesh >= 0 && n.lodLevel <= 0 ? n.instances.size() : 0;
    }
    return count;
}

float Scene::animationDuration() const {
    float d = 0.0f;
    for (const Animation& a : animations) {
        d = std::max(d, a.duration);
    }
    return d;
}

void Scene::selectVariant(int chosen) {
    variant = chosen;
    for (Mesh& mesh : meshes) {
        for (Primitive& prim : mesh.primitives) {
            if (prim.variantMaterials.empty()) {
                continue;
            }
            prim.material = prim.defaultMaterial;
            for (const VariantMapping& m : prim.variantMaterials) {
                if (m.variant == chosen) {
                    prim.material = m.material;
                }
            }
        }
    }
}

std::vector<std::string> materialExtensions(const Material& m) {
    std::vector<std::string> names;
    auto add = [&](bool used, const char* name) {
        if (used) {
            names.emplace_back(name);
        }
    };
    add(m.specularGlossiness.present, "KHR_materials_pbrSpecularGlossiness");
    add(m.unlit, "KHR_materials_unlit");
    add(m.clearcoat.enabled(), "KHR_materials_clearcoat");
    add(m.specular.present, "KHR_materials_specular");
    add(m.sheen.enabled(), "KHR_materials_sheen");
    add(m.ior != 1.5f, "KHR_materials_ior");
    add(m.emissiveStrength != 1.0f, "KHR_materials_emissive_strength");
    return names;
}

} // namespace cliphud
