#include "render/lighting/light_list.h"

#include <algorithm>
#include <cmath>

namespace cliphud {

float effectiveRange(const Light& light, float cutoff) {
    if (light.type == Light::Type::Directional) {
        return 0.0f;
    }
    if (light.range > 0.0f) {
        return light.range;
    }
    const glm::vec3 radiance = light.colour * light.intensity;
    const float brightest = std::max(radiance.r, std::max(radiance.g, radiance.b));
    // A dark light reaches nowhere, but a zero range reads as "infinite" in the shader: keep it
    // a hair above zero.
    return std::max(1e-4f, std::sqrt(brightest / std::max(cutoff, 1e-12f)));
}

std::vector<GpuLight> packLights(const Scene& scene, const LightingOptions& options) {
    std::vector<GpuLight> out;
    if (scene.lights.empty()) {
        GpuLight sun{};
        sun.position = glm::vec4(0.0f);
        sun.direction = glm::vec4(glm::normalize(scene.sun.direction), 0.0f);
        sun.radiance = glm::vec4(scene.sun.colour * scene.sun.intensity, 0.0f);
        sun.cone = glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
        out.push_back(sun);
        return out;
    }
    out.reserve(scene.lights.size());
    for (const Light& light : scene.lights) {
        GpuLight g{};
        g.cone = glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
        if (light.node < 0 || std::size_t(light.node) >= scene.nodes.size()) {
            g.position = glm::vec4(0.0f, 0.0f, 0.0f, -1.0f);
            out.push_back(g);
            continue;
        }
        const glm::mat4& world = scene.nodes[std::size_t(light.node)].world;
        const float type = light.type == Light::Type::Directional ? 0.0f
                           : light.type == Light::Type::Point     ? 1.0f
                                                                  : 2.0f;
        g.position = glm::vec4(glm::vec3(world[3]), type);
        glm::vec3 forward = -glm::vec3(world[2]);
        const float length = glm::length(forward);
        forward = length > 0.0f ? forward / length : glm::vec3(0.0f, 0.0f, -1.0f);
        g.direction = glm::vec4(forward, effectiveRange(light, options.cutoff));
        g.radiance = glm::vec4(light.colour * light.intensity, 0.0f);
        if (light.type == Light::Type::Spot) {
            // KHR_lights_punctual's recommended smooth cone falloff.
            const float cosOuter = std::cos(light.outerConeAngle);
            const float cosInner = std::cos(light.innerConeAngle);
            const float scale = 1.0f / std::max(1e-3f, cosInner - cosOuter);
            g.cone.x = scale;
            g.cone.y = -cosOuter * scale;
        }
        out.push_back(g);
    }
    return out;
}

void LightBuffer::upload(const std::vector<GpuLight>& lights) {
    mCount = int(lights.size());
    const std::size_t wanted = std::max<std::size_t>(1, lights.size());
    if (!mBuffer || wanted > mCapacity) {
        // Grow by doubling so a scene whose light count creeps up does not reallocate each frame.
        mCapacity = std::max(wanted, mCapacity * 2);
        GLuint name = 0;
        glCreateBuffers(1, &name);
        glNamedBufferStorage(name, GLsizeiptr(mCapacity * sizeof(GpuLight)), nullptr,
                             GL_DYNAMIC_STORAGE_BIT);
        mBuffer = gl::BufferHandle(name);
    }
    if (!lights.empty()) {
        glNamedBufferSubData(mBuffer.get(), 0, GLsizeiptr(lights.size() * sizeof(GpuLight)),
                             lights.data());
    }
}

void LightBuffer::bind(GLuint binding) const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, mBuffer.get());
}

} // namespace cliphud
