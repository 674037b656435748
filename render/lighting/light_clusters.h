#pragma once
// Clustered light culling (Olsson et al. 2012), the math apart from GL: the view frustum cut
// into tiles of the screen (x, y) times depth slices (exponential in view depth for a
// perspective camera, linear for an orthographic one), and which point and spot lights' range
// spheres touch each cluster's box in view space. shaders/light_cull.comp does the same on the
// GPU and shaders/light_clusters.glsl finds a pixel's cluster; this file is what they are
// tested against. The box of a cluster contains its piece of the frustum, so the assignment is
// conservative: a light that reaches a point of the cluster is always in its list.

#include "render/lighting/light_list.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cliphud {

// Tiles across, tiles down, depth slices: 16x9 tiles keep them near square on a 16:9 view,
// and 24 exponential slices keep a cluster's depth about as deep as it is wide.
inline const glm::ivec3 kLightClusterGrid(16, 9, 24);

struct ClusterGrid {
    glm::ivec3 size{16, 9, 24}; // tiles across, tiles down, depth slices
    float nearDepth = 0.1f;     // view depth (positive, metres) of the first slice's front
    float farDepth = 100.0f;    // and of the last slice's back: no culled light reaches beyond
    bool orthographic = false;
    glm::mat4 inverseProjection{1.0f};
    int clusters() const { return size.x * size.y * size.z; }
};

// Point and spot lights (placed, switched on) among the packed lights.
int cullableLights(const std::vector<GpuLight>& lights);

// The point and spot lights whose range sphere's box meets the view frustum of `viewProj`
// (conservative: Frustum keeps a box unless it lies wholly outside one plane): the only ones
// the cull tests against each cluster, so the many lights out of view cost one test each, on
// the CPU. In light order.
std::vector<std::uint32_t> lightsInView(const std::vector<GpuLight>& lights,
                                        const glm::mat4& viewProj, bool infiniteFar);

// The grid for a view: the slices run from the camera's near plane to the farthest point any
// of `inView` (indices into `lights`) reaches along the view (or the far plane, if nearer), so
// none is wasted on depths no light reaches. `view` may be mirrored (any isometry).
ClusterGrid clusterGridFor(const std::vector<GpuLight>& lights,
                           const std::vector<std::uint32_t>& inView, const glm::mat4& view,
                           const glm::mat4& projection, bool orthographic, float zNear, float zFar,
                           const glm::ivec3& size);

// View depth of the front of slice `z` (z = size.z: the back of the last).
float sliceDepth(const ClusterGrid& grid, int z);

struct ClusterBox {
    glm::vec3 min, max; // view space
};
// The view-space box around cluster (x, y, z), a hair wider so that a pixel on a border finds
// its lights from either side.
ClusterBox clusterBox(const ClusterGrid& grid, int x, int y, int z);

// The cluster a pixel at window position `pixel` (of a width x height view) and view depth
// `depth` falls in, as light_clusters.glsl finds it; -1 beyond the last slice (no culled light
// reaches there).
int clusterOf(const ClusterGrid& grid, glm::vec2 pixel, glm::ivec2 viewport, float depth);

bool sphereTouchesBox(const glm::vec3& centre, float radius, const ClusterBox& box);

// Every cluster's light indices (into `lights`), in light order: the CPU reference of the cull.
std::vector<std::vector<int>>
assignLights(const ClusterGrid& grid, const std::vector<GpuLight>& lights, const glm::mat4& view);

} // namespace cliphud
