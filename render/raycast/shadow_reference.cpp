#include "render/raycast/shadow_reference.h"

#include <algorithm>
#include <cmath>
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
            float lit = 0.0f;
            if (!light.directional || light.angularRadius <= 0.0f) {
                lit = bvh.occluded(p + n * eps, toLight, 0.0f, tMax - eps) ? 0.0f : 1.0f;
            } else {
                // 8 x 8 strata over the disc (concentric mapping), each ray toward its centre.
                const glm::vec3 t = glm::normalize(glm::cross(
                    std::fabs(toLight.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0),
                    toLight));
                const glm::vec3 bt = glm::cross(toLight, t);
                const float spread = std::tan(light.angularRadius);
                int through = 0;
                for (int i = 0; i < 8; ++i) {
                    for (int j = 0; j < 8; ++j) {
                        const float u = (float(i) + 0.5f) / 4.0f - 1.0f;
                        const float v = (float(j) + 0.5f) / 4.0f - 1.0f;
                        float r, phi;
                        if (std::fabs(u) > std::fabs(v)) {
                            r = u;
                            phi = 0.78539816f * v / u;
                        } else {
                            r = v;
                            phi = 1.57079633f - 0.78539816f * u / v;
                        }
                        const glm::vec3 d = glm::normalize(
                            toLight + spread * r * (std::cos(phi) * t + std::sin(phi) * bt));
                        if (glm::dot(n, d) > 0.0f && !bvh.occluded(p + n * eps, d, 0.0f, tMax)) {
                            ++through;
                        }
                    }
                }
                lit = float(through) / 64.0f;
            }
            out.visibility[std::size_t(y) * std::size_t(width) + std::size_t(x)] = lit;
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
