#include "render/raycast/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cliphud {
namespace {

constexpr std::uint32_t kLeafSize = 4;
constexpr int kBins = 12;
constexpr int kMaxDepth = 48; // traversal's stack holds it

struct Box {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};
    void grow(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void grow(const Box& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    float area() const {
        if (min.x > max.x) {
            return 0.0f;
        }
        const glm::vec3 e = max - min;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

Box triangleBox(const BvhTriangle& t) {
    Box b;
    b.grow(t.a);
    b.grow(t.b);
    b.grow(t.c);
    return b;
}

// Moller-Trumbore; t of the hit, or a negative number.
float intersect(const BvhTriangle& tri, const glm::vec3& o, const glm::vec3& d) {
    const glm::vec3 e1 = tri.b - tri.a;
    const glm::vec3 e2 = tri.c - tri.a;
    const glm::vec3 p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::fabs(det) < 1e-12f) {
        return -1.0f;
    }
    const float inv = 1.0f / det;
    const glm::vec3 s = o - tri.a;
    const float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) {
        return -1.0f;
    }
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(d, q) * inv;
    if (v < 0.0f || u + v > 1.0f) {
        return -1.0f;
    }
    return glm::dot(e2, q) * inv;
}

// Entry distance of the ray into the box within [tMin, tMax], or tMax's successor on a miss.
bool slab(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& o, const glm::vec3& inv,
          float tMin, float tMax, float& entry) {
    const glm::vec3 t0 = (lo - o) * inv;
    const glm::vec3 t1 = (hi - o) * inv;
    const glm::vec3 near = glm::min(t0, t1);
    const glm::vec3 far = glm::max(t0, t1);
    entry = std::max(std::max(near.x, near.y), std::max(near.z, tMin));
    const float exit = std::min(std::min(far.x, far.y), std::min(far.z, tMax));
    return entry <= exit;
}

void addPrimitive(const Primitive& p, const glm::mat4& m, std::vector<BvhTriangle>& out) {
    if (p.mode != PrimitiveMode::Triangles) {
        return;
    }
    auto at = [&](std::size_t i) { return glm::vec3(m * glm::vec4(p.vertices[i].position, 1.0f)); };
    const std::size_t n = p.indices.empty() ? p.vertices.size() : p.indices.size();
    for (std::size_t i = 0; i + 2 < n; i += 3) {
        std::size_t i0 = i, i1 = i + 1, i2 = i + 2;
        if (!p.indices.empty()) {
            i0 = p.indices[i0];
            i1 = p.indices[i1];
            i2 = p.indices[i2];
        }
        if (i0 >= p.vertices.size() || i1 >= p.vertices.size() || i2 >= p.vertices.size()) {
            continue;
        }
        out.push_back({at(i0), at(i1), at(i2)});
    }
}

} // namespace

TriangleBvh TriangleBvh::fromScene(const Scene& scene) {
    std::vector<BvhTriangle> triangles;
    for (const cliphud::Node& node : scene.nodes) {
        if (node.mesh < 0 || std::size_t(node.mesh) >= scene.meshes.size()) {
            continue;
        }
        if (node.lodLevel > 0) {
            continue; // the reference casts against each object's finest level of detail
        }
        for (const Primitive& p : scene.meshes[std::size_t(node.mesh)].primitives) {
            if (node.instances.empty()) {
                addPrimitive(p, node.world, triangles);
            }
            for (const glm::mat4& instance : node.instances) {
                addPrimitive(p, node.world * instance, triangles);
            }
        }
    }
    return TriangleBvh(std::move(triangles));
}

TriangleBvh::TriangleBvh(std::vector<BvhTriangle> triangles) : mTriangles(std::move(triangles)) {
    mCentroids.reserve(mTriangles.size());
    for (const BvhTriangle& t : mTriangles) {
        mCentroids.push_back((t.a + t.b + t.c) / 3.0f);
    }
    mNodes.reserve(2 * mTriangles.size() / kLeafSize + 1);
    if (!mTriangles.empty()) {
        build(0, std::uint32_t(mTriangles.size()), 0);
    }
}

std::uint32_t TriangleBvh::build(std::uint32_t begin, std::uint32_t end, int depth) {
    const std::uint32_t index = std::uint32_t(mNodes.size());
    mNodes.push_back({});
    Box bounds, centres;
    for (std::uint32_t i = begin; i < end; ++i) {
        bounds.grow(triangleBox(mTriangles[i]));
        centres.grow(mCentroids[i]);
    }
    mNodes[index].min = bounds.min;
    mNodes[index].max = bounds.max;
    const std::uint32_t count = end - begin;
    const glm::vec3 extent = centres.max - centres.min;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                     : extent.y >= extent.z                       ? 1
                                                                  : 2;
    if (count <= kLeafSize || depth >= kMaxDepth - 1 || extent[axis] <= 0.0f) {
        mNodes[index].first = begin;
        mNodes[index].count = count;
        return index;
    }
    // Binned surface-area heuristic along the widest centroid axis.
    Box binBox[kBins];
    std::uint32_t binCount[kBins] = {};
    const float scale = float(kBins) / extent[axis];
    auto binOf = [&](std::uint32_t i) {
        return std::min(kBins - 1, int((mCentroids[i][axis] - centres.min[axis]) * scale));
    };
    for (std::uint32_t i = begin; i < end; ++i) {
        const int b = binOf(i);
        ++binCount[b];
        binBox[b].grow(triangleBox(mTriangles[i]));
    }
    float bestCost = std::numeric_limits<float>::max();
    int bestSplit = kBins / 2;
    for (int split = 1; split < kBins; ++split) {
        Box left, right;
        std::uint32_t nl = 0, nr = 0;
        for (int b = 0; b < split; ++b) {
            left.grow(binBox[b]);
            nl += binCount[b];
        }
        for (int b = split; b < kBins; ++b) {
            right.grow(binBox[b]);
            nr += binCount[b];
        }
        const float cost = left.area() * float(nl) + right.area() * float(nr);
        if (nl > 0 && nr > 0 && cost < bestCost) {
            bestCost = cost;
            bestSplit = split;
        }
    }
    std::uint32_t mid = begin;
    for (std::uint32_t i = begin; i < end; ++i) {
        if (binOf(i) < bestSplit) {
            std::swap(mTriangles[i], mTriangles[mid]);
            std::swap(mCentroids[i], mCentroids[mid]);
            ++mid;
        }
    }
    if (mid == begin || mid == end) {
        mid = begin + count / 2; // every centroid in one bin: split the list in halves
    }
    build(begin, mid, depth + 1);
    const std::uint32_t right = build(mid, end, depth + 1);
    mNodes[index].first = right;
    mNodes[index].count = 0;
    return index;
}

template <bool AnyHit>
TriangleBvh::Hit TriangleBvh::trace(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                                    float tMax) const {
    if (mNodes.empty()) {
        return {};
    }
    // A zero component makes its slabs infinite, which the min/max above handle.
    const glm::vec3 inv = 1.0f / direction;
    std::uint32_t stack[kMaxDepth + 1];
    int top = 0;
    stack[top++] = 0;
    Hit best;
    float limit = tMax;
    while (top > 0) {
        const BvhNode& n = mNodes[stack[--top]];
        float entry = 0.0f;
        if (!slab(n.min, n.max, origin, inv, tMin, limit, entry)) {
            continue;
        }
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                const float t = intersect(mTriangles[i], origin, direction);
                if (t > tMin && t < limit) {
                    best = {t, i};
                    if (AnyHit) {
                        return best;
                    }
                    limit = t;
                }
            }
            continue;
        }
        const std::uint32_t self = std::uint32_t(&n - mNodes.data());
        stack[top++] = n.first;  // right
        stack[top++] = self + 1; // left, next in the array
    }
    return best;
}

bool TriangleBvh::occluded(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                           float tMax) const {
    return trace<true>(origin, direction, tMin, tMax).t > 0.0f;
}

float TriangleBvh::nearest(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                           float tMax) const {
    return trace<false>(origin, direction, tMin, tMax).t;
}

TriangleBvh::Hit TriangleBvh::nearestHit(const glm::vec3& origin, const glm::vec3& direction,
                                         float tMin, float tMax) const {
    return trace<false>(origin, direction, tMin, tMax);
}

} // namespace cliphud
