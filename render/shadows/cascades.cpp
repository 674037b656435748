#include "render/shadows/cascades.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace cliphud {

std::vector<float> cascadeSplits(float zNear, float zFar, int count, float lambda) {
    count = std::max(1, count);
    zNear = std::max(zNear, 1e-3f);
    zFar = std::max(zFar, zNear * 1.001f);
    std::vector<float> splits(std::size_t(count) + 1);
    for (int i = 0; i <= count; ++i) {
        const float t = float(i) / float(count);
        const float logarithmic = zNear * std::pow(zFar / zNear, t);
        const float uniform = zNear + (zFar - zNear) * t;
        splits[std::size_t(i)] = lambda * logarithmic + (1.0f - lambda) * uniform;
    }
    splits.front() = zNear;
    splits.back() = zFar;
    return splits;
}

glm::mat4 lightRotation(const glm::vec3& lightDirection) {
    const glm::vec3 d = glm::normalize(lightDirection);
    const glm::vec3 up = std::abs(d.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    return glm::lookAt(glm::vec3(0.0f), d, up);
}

CascadeFit fitCascade(const Camera& camera, float aspect, float zNear, float zFar,
                      const glm::vec3& lightDirection, int mapSize, const Bounds& casters,
                      bool snap) {
    CascadeFit fit;
    const glm::vec3 forward = -camera.backward();
    float centreDepth = 0.0f;
    if (camera.orthographic) {
        const float halfWidth = std::abs(camera.ymag) * aspect;
        const float halfDepth = 0.5f * (zFar - zNear);
        centreDepth = 0.5f * (zNear + zFar);
        fit.radius =
            std::sqrt(halfWidth * halfWidth + camera.ymag * camera.ymag + halfDepth * halfDepth);
    } else {
        // The slice's corners lie at distance z * k from the axis (k^2 = tan^2(fov/2) *
        // (1 + aspect^2)); the sphere through both rings has its centre on the axis at
        // (n + f)(1 + k^2) / 2, or at the far ring's centre when that lies beyond it.
        const float t = std::tan(0.5f * camera.fovY);
        const float k2 = t * t * (1.0f + aspect * aspect);
        centreDepth = std::min(zFar, 0.5f * (zNear + zFar) * (1.0f + k2));
        const float dz = centreDepth - zNear;
        fit.radius =
            std::sqrt(std::max(dz * dz + zNear * zNear * k2,
                               (zFar - centreDepth) * (zFar - centreDepth) + zFar * zFar * k2));
    }
    // Round the radius up to a fixed step so float noise in it cannot move the texel size.
    fit.radius = std::ceil(fit.radius * 16.0f) / 16.0f;
    fit.centre = camera.eye + forward * centreDepth;
    fit.view = lightRotation(lightDirection);
    fit.texelWorld = 2.0f * fit.radius / float(std::max(1, mapSize));

    glm::vec3 c = glm::vec3(fit.view * glm::vec4(fit.centre, 1.0f));
    if (snap) {
        c.x = std::floor(c.x / fit.texelWorld) * fit.texelWorld;
        c.y = std::floor(c.y / fit.texelWorld) * fit.texelWorld;
    }
    // Depth: from the nearest caster toward the light (the scene's bounds) to the far side of
    // the sphere. Light space looks down -z, so toward the light is +z.
    float top = c.z + fit.radius;
    if (!casters.empty) {
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner((i & 1) ? casters.max.x : casters.min.x,
                                   (i & 2) ? casters.max.y : casters.min.y,
                                   (i & 4) ? casters.max.z : casters.min.z);
            top = std::max(top, (fit.view * glm::vec4(corner, 1.0f)).z);
        }
    }
    top += 0.01f * fit.radius + 0.1f;
    const float bottom = c.z - fit.radius;
    const glm::mat4 proj = glm::ortho(c.x - fit.radius, c.x + fit.radius, c.y - fit.radius,
                                      c.y + fit.radius, -top, -bottom);
    fit.viewProj = proj * fit.view;
    return fit;
}

} // namespace cliphud
