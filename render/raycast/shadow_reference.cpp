#include "render/raycast/shadow_reference.h"

#include <algorithm>
#include <thread>

namespace cliphud {

ReferenceShadows referenceShadows(const TriangleBvh& bvh, const Camera& camera, int width,
                                  int height, const ReferenceLight& light) {
    ReferenceShadows out;
    out.width = width;
    out.height = height;
    out.visibility.assign(std::size_t(width) * std::size_t(height), -1.0f);
    const float aspect = float(width) / float(std::max(1, height));
    const glm::mat4 inverse = glm::inverse(camera.projection(aspect) * camera.view());
    auto unproject = [&](float x, float y, float z) {
        const glm::vec4 p = inverse * glm::vec4(x, y, z, 1.0f);
        return glm::vec3(p) / p.w;
    };
    auto row = [&](int y) {
        for (int x = 0; x < width; ++x) {
            const float nx = (float(x) + 0.5f) / float(width) * 2.0f - 1.0f;
            const float ny = (float(y) + 0.5f) / float(height) * 2.0f - 1.0f;
            // Near plane and the middle of the depth range: both finite with an infinite far.
            const glm::vec3 a = unproject(nx, ny, -1.0f);
            const glm::vec3 b = unproject(nx, ny, 0.0f);
            const glm::vec3 dir = glm::normalize(b - a);
            const TriangleBvh::Hit hit = bvh.nearestHit(a, dir, 0.0f, 1e30f);
            if (hit.t <= 0.0f) {
                continue;
            }
            const glm::vec3 p = a + dir * hit.t;
            const BvhTriangle& tri = bvh.triangle(hit.triangle);
            glm::vec3 n = glm::cross(tri.b - tri.a, tri.c - tri.a);
            const float len = glm::length(n);
            if (len <= 0.0f) {
                continue;
            }
            n /= len;
            if (glm::dot(n, dir) > 0.0f) {
                n = -n; // the side the camera sees
            }
            glm::vec3 toLight;
            float tMax = 1e30f;
            if (light.directional) {
                toLight = -glm::normalize(light.direction);
            } else {
                toLight = light.position - p;
                tMax = glm::length(toLight);
                toLight /= std::max(tMax, 1e-20f);
            }
            if (glm::dot(n, toLight) <= 0.0f) {
                continue;
            }
            // Off the surface by a hair that grows with distance (float precision of p).
            const float eps = 1e-4f * (1.0f + hit.t);
            const bool shadowed = bvh.occluded(p + n * eps, toLight, 0.0f, tMax - eps);
            out.visibility[std::size_t(y) * std::size_t(width) + std::size_t(x)] =
                shadowed ? 0.0f : 1.0f;
        }
    };
    const int workers = std::max(1, int(std::min(8u, std::thread::hardware_concurrency())));
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) {
        threads.emplace_back([&, w] {
            for (int y = w; y < height; y += workers) {
                row(y);
            }
        });
    }
    for (std::thread& t : threads) {
        t.join();
    }
    return out;
}

} // namespace cliphud
