#include "render/scene/gltf_tangents.h"

#include "render/scene/mikktspace.h"

#include <limits>

namespace cliphud::gltf {

std::vector<std::uint32_t> generateTangents(ImportContext& ctx, Primitive& prim,
                                            const TextureRef& normalTexture,
                                            const std::string& where) {
    const std::size_t vertexCount = prim.vertices.size();
    const bool indexed = !prim.indices.empty();
    std::vector<glm::vec3> positions(vertexCount);
    std::vector<glm::vec3> normals(vertexCount);
    std::vector<glm::vec2> uvs(vertexCount);
    const glm::mat3 transform = normalTexture.uvTransform();
    for (std::size_t i = 0; i < vertexCount; ++i) {
        const Vertex& v = prim.vertices[i];
        positions[i] = v.position;
        normals[i] = v.normal;
        glm::vec2 uv = normalTexture.texCoord == 1 ? v.uv1 : v.uv0;
        uvs[i] = glm::vec2(transform * glm::vec3(uv, 1.0f));
    }
    std::vector<std::uint32_t> sequence;
    if (!indexed) {
        sequence.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) {
            sequence[i] = std::uint32_t(i);
        }
    }
    const std::vector<std::uint32_t>& corners = indexed ? prim.indices : sequence;
    std::vector<glm::vec4> tangents = mikkTSpaceTangents(positions, normals, uvs, corners);
    for (glm::vec4& t : tangents) {
        t.w = -t.w; // glTF's bitangent runs towards decreasing v: see the header
    }
    prim.hasTangents = true;
    std::vector<std::uint32_t> copiedFrom;
    if (!indexed) {
        for (std::size_t i = 0; i < vertexCount; ++i) {
            prim.vertices[i].tangent = tangents[i];
        }
        return copiedFrom;
    }

    // Each vertex starts a chain of itself and its copies, one tangent each.
    constexpr std::uint32_t kEnd = std::numeric_limits<std::uint32_t>::max();
    std::vector<bool> given(vertexCount, false);
    std::vector<std::uint32_t> nextCopy(vertexCount, kEnd);
    for (std::size_t c = 0; c < corners.size(); ++c) {
        std::uint32_t v = prim.indices[c];
        const glm::vec4& t = tangents[c];
        if (v >= vertexCount) {
            continue; // the importer refuses such indices; nothing to give a tangent to
        }
        if (!given[v]) {
            given[v] = true;
            prim.vertices[v].tangent = t;
            continue;
        }
        std::uint32_t u = v;
        while (prim.vertices[u].tangent != t && nextCopy[u] != kEnd) {
            u = nextCopy[u];
        }
        if (prim.vertices[u].tangent != t) {
            if (prim.vertices.size() >= kEnd) {
                ctx.fail(where + " needs more than 2^32 vertices once split for its tangents");
            }
            ctx.reserveDecoded(sizeof(Vertex), where + " (vertices split for tangents)");
            std::uint32_t copy = std::uint32_t(prim.vertices.size());
            Vertex split = prim.vertices[v];
            split.tangent = t;
            prim.vertices.push_back(split);
            nextCopy.push_back(kEnd);
            nextCopy[u] = copy;
            copiedFrom.push_back(v);
            u = copy;
        }
        prim.indices[c] = u;
    }
    return copiedFrom;
}

namespace {

// A split vertex keeps its skin influences and morph deltas, which live outside Vertex.
void copyVertexData(Primitive& prim, const std::vector<std::uint32_t>& copied) {
    if (copied.empty()) {
        return;
    }
    const std::size_t sets = std::size_t(prim.skinSets);
    for (std::uint32_t from : copied) {
        for (std::size_t s = 0; s < sets; ++s) {
            JointInfluence influence = prim.influences[std::size_t(from) * sets + s];
            prim.influences.push_back(influence);
        }
    }
    for (MorphTarget& target : prim.targets) {
        for (std::vector<glm::vec3>* deltas : {&target.position, &target.normal, &target.tangent}) {
            if (deltas->empty()) {
                continue;
            }
            for (std::uint32_t from : copied) {
                glm::vec3 delta = (*deltas)[from];
                deltas->push_back(delta);
            }
        }
    }
}

} // namespace

void generateMissingTangents(ImportContext& ctx, std::vector<Mesh>& meshes,
                             const std::vector<Material>& materials) {
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        for (std::size_t p = 0; p < meshes[m].primitives.size(); ++p) {
            Primitive& prim = meshes[m].primitives[p];
            if (prim.mode != PrimitiveMode::Triangles || prim.hasTangents || prim.material < 0) {
                continue;
            }
            // The base's normal map, else the clear coat's (KHR_materials_clearcoat), gives the
            // uv frame.
            const Material& material = materials[std::size_t(prim.material)];
            const TextureRef& normals = material.normalTexture.valid()
                                            ? material.normalTexture
                                            : material.clearcoat.normalTexture;
            if (!normals.valid()) {
                continue;
            }
            std::vector<std::uint32_t> copied = generateTangents(
                ctx, prim, normals,
                describe("mesh", m, meshes[m].name) + " primitive " + std::to_string(p));
            copyVertexData(prim, copied);
        }
    }
}

} // namespace cliphud::gltf
