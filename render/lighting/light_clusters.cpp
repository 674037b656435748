#include "render/lighting/light_clusters.h"

#include "render/frustum.h"

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

bool culled(const GpuLight& light) {
    const int type = int(light.position.w);
    return type == 1 || type == 2;
}

} // namespace

int cullableLights(const std::vector<GpuLight>& lights) {
    return int(std::count_if(lights.begin(), lights.end(), culled));
}

std::vector<std::uint32_t> lightsInView(const std::vector<GpuLight>& lights,
                                        const glm::mat4& viewProj, bool infiniteFar) {
    const Frustum frustum(viewProj, infiniteFar);
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (!culled(lights[i])) {
            continue;
        }
        Bounds sphere;
        const glm::vec3 c(lights[i].position);
        const float r = lights[i].direction.w;
        sphere.add(c - glm::vec3(r));
        sphere.add(c + glm::vec3(r));
        if (frustum.intersects(sphere)) {
            out.push_back(std::uint32_t(i));
        }
    }
    return out;
}

ClusterGrid clusterGridFor(const std::vector<GpuLight>& lights,
                           const std::vector<std::uint32_t>& inView, const glm::mat4& view,
                           const glm::mat4& projection, bool orthographic, float zNear, float zFar,
                           const glm::ivec3& size) {
    ClusterGrid grid;
    grid.size = glm::max(size, glm::ivec3(1));
    grid.orthographic = orthographic;
    grid.inverseProjection = glm::inverse(projection);
    // Exponential slices need a front above zero; an orthographic view may start at 0.
    grid.nearDepth = orthographic ? zNear : std::max(zNear, 1e-4f);
    float reach = grid.nearDepth;
    for (std::uint32_t i : inView) {
        const GpuLight& l = lights[i];
        const float depth = -(view * glm::vec4(glm::vec3(l.position), 1.0f)).z;
        reach = std::max(reach, depth + l.direction.w);
    }
    float far = zFar > 0.0f ? std::min(zFar, reach) : reach;
    // A hair past the farthest reach, so a point there still finds its last slice.
    far = far * 1.001f + 1e-3f;
    grid.farDepth = std::max(far, grid.nearDepth + 1e-3f);
    if (!orthographic) {
        grid.farDepth = std::max(grid.farDepth, grid.nearDepth * 1.01f);
    }
    return grid;
}

float sliceDepth(const ClusterGrid& grid, int z) {
    const float t = float(z) / float(grid.size.z);
    if (grid.orthographic) {
        return grid.nearDepth + (grid.farDepth - grid.nearDepth) * t;
    }
    return grid.nearDepth * std::pow(grid.farDepth / grid.nearDepth, t);
}

ClusterBox clusterBox(const ClusterGrid& grid, int x, int y, int z) {
    const float d0 = sliceDepth(grid, z);
    const float d1 = sliceDepth(grid, z + 1);
    ClusterBox box{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (int corner = 0; corner < 4; ++corner) {
        const float nx = 2.0f * float(x + (corner & 1)) / float(grid.size.x) - 1.0f;
        const float ny = 2.0f * float(y + (corner >> 1)) / float(grid.size.y) - 1.0f;
        glm::vec4 p = grid.inverseProjection * glm::vec4(nx, ny, -1.0f, 1.0f);
        const glm::vec3 v = glm::vec3(p) / p.w;
        for (float d : {d0, d1}) {
            // Perspective: along the ray through the corner; orthographic: straight back.
            const glm::vec3 q =
                grid.orthographic ? glm::vec3(v.x, v.y, -d) : v * (d / std::max(-v.z, 1e-20f));
            box.min = glm::min(box.min, q);
            box.max = glm::max(box.max, q);
        }
    }
    const float pad = 1e-4f * std::max(1.0f, d1);
    box.min -= pad;
    box.max += pad;
    return box;
}

int clusterOf(const ClusterGrid& grid, glm::vec2 pixel, glm::ivec2 viewport, float depth) {
    if (depth > grid.farDepth) {
        return -1;
    }
    const int x =
        std::clamp(int(pixel.x * float(grid.size.x) / float(viewport.x)), 0, grid.size.x - 1);
    const int y =
        std::clamp(int(pixel.y * float(grid.size.y) / float(viewport.y)), 0, grid.size.y - 1);
    float t = grid.orthographic ? (depth - grid.nearDepth) / (grid.farDepth - grid.nearDepth)
                                : std::log(std::max(depth, 1e-20f) / grid.nearDepth) /
                                      std::log(grid.farDepth / grid.nearDepth);
    const int z = std::clamp(int(t * float(grid.size.z)), 0, grid.size.z - 1);
    return (z * grid.size.y + y) * grid.size.x + x;
}

bool sphereTouchesBox(const glm::vec3& centre, float radius, const ClusterBox& box) {
    const glm::vec3 nearest = glm::clamp(centre, box.min, box.max);
    const glm::vec3 d = centre - nearest;
    return glm::dot(d, d) <= radius * radius;
}

std::vector<std::vector<int>>
assignLights(const ClusterGrid& grid, const std::vector<GpuLight>& lights, const glm::mat4& view) {
    std::vector<std::vector<int>> out(std::size_t(grid.clusters()));
    for (int z = 0; z < grid.size.z; ++z) {
        for (int y = 0; y < grid.size.y; ++y) {
            for (int x = 0; x < grid.size.x; ++x) {
                const ClusterBox box = clusterBox(grid, x, y, z);
                auto& list = out[std::size_t((z * grid.size.y + y) * grid.size.x + x)];
                for (std::size_t i = 0; i < lights.size(); ++i) {
                    if (!culled(lights[i])) {
                        continue;
                    }
                    const glm::vec3 c =
                        glm::vec3(view * glm::vec4(glm::vec3(lights[i].position), 1.0f));
                    if (sphereTouchesBox(c, lights[i].direction.w, box)) {
                        list.push_back(int(i));
                    }
                }
            }
        }
    }
    return out;
}

} // namespace cliphud
