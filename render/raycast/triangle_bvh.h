#pragma once
// The scene's triangles in world space under a bounding volume hierarchy, for exact ray queries
// on the CPU: the reference that shadow maps are measured against (`cliphud bench shadows`).
// Built from the current world matrices (instances included); skinned and morphed primitives are
// taken in their bind pose, points and lines are left out (they cast no shadow). Alpha is
// ignored: every triangle is opaque to a ray.

#include "render/scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace cliphud {

struct BvhTriangle {
    glm::vec3 a, b, c;
};

class TriangleBvh {
public:
    explicit TriangleBvh(std::vector<BvhTriangle> triangles);
    static TriangleBvh fromScene(const Scene& scene);

    // Whether some triangle is hit at a distance in (tMin, tMax) along origin + t * direction
    // (direction need not be unit; t is in its units).
    bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                  float tMax) const;
    // The nearest hit's t in (tMin, tMax), or a negative number when there is none.
    float nearest(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                  float tMax) const;
    // The same, with the triangle hit (its geometric normal, for instance).
    struct Hit {
        float t = -1.0f;
        std::uint32_t triangle = 0;
    };
    Hit nearestHit(const glm::vec3& origin, const glm::vec3& direction, float tMin,
                   float tMax) const;
    const BvhTriangle& triangle(std::uint32_t i) const { return mTriangles[i]; }

    std::size_t triangleCount() const { return mTriangles.size(); }
    std::size_t nodeCount() const { return mNodes.size(); }

private:
    struct BvhNode {
        glm::vec3 min, max;
        std::uint32_t first = 0; // leaf: first triangle; inner: the right child (left is next)
        std::uint32_t count = 0; // triangles in a leaf, 0 for an inner node
    };
    std::uint32_t build(std::uint32_t begin, std::uint32_t end, int depth);
    template <bool AnyHit>
    Hit trace(const glm::vec3& origin, const glm::vec3& direction, float tMin, float tMax) const;

    std::vector<BvhTriangle> mTriangles;
    std::vector<glm::vec3> mCentroids;
    std::vector<BvhNode> mNodes;
};

} // namespace cliphud
