#include "render/scene/instance_culling.h"

#include <algorithm>

namespace cliphud {
namespace {

// The world box of a node-space box under `m` (Arvo: each axis of the result from the absolute
// matrix entries).
Bounds worldBox(const Bounds& box, const glm::mat4& m) {
    const glm::vec3 centre = (box.min + box.max) * 0.5f;
    const glm::vec3 half = (box.max - box.min) * 0.5f;
    const glm::vec3 c = glm::vec3(m * glm::vec4(centre, 1.0f));
    glm::vec3 e(0.0f);
    for (int col = 0; col < 3; ++col) {
        e += glm::abs(glm::vec3(m[col])) * half[col];
    }
    Bounds out;
    out.add(c - e);
    out.add(c + e);
    return out;
}

} // namespace

InstanceRange VisibleInstances::add(const Scene& scene, const GpuScene& gpu, const GpuDraw& draw,
                                    const Frustum* frustum, const LodSelection* lod) {
    InstanceRange range;
    range.first = int(mData.size());
    const std::vector<GpuInstance>& all = gpu.instanceData();
    const Node& node = scene.nodes[std::size_t(draw.node)];
    const Bounds& local =
        scene.meshes[std::size_t(node.mesh)].primitives[std::size_t(draw.meshPrimitive)].bounds;
    // A deformed mesh moves out of its loaded bounds: its instances are all kept.
    if (draw.deformed >= 0) {
        frustum = nullptr;
    }
    for (int group = 0; group < 2; ++group) {
        const int begin = draw.firstInstance + (group == 0 ? 0 : draw.upright);
        const int end = begin + (group == 0 ? draw.upright : draw.mirrored);
        for (int i = begin; i < end; ++i) {
            const GpuInstance& instance = all[std::size_t(i)];
            if (lod && !lod->instanceDrawn(scene, draw.node, i - draw.firstInstance)) {
                continue;
            }
            if (frustum && !local.empty &&
                !frustum->intersects(worldBox(local, node.world * instance.model))) {
                continue;
            }
            mData.push_back(instance);
            ++(group == 0 ? range.upright : range.mirrored);
        }
    }
    return range;
}

void VisibleInstances::bind(gl::Buffer& stream, unsigned binding) const {
    const std::size_t bytes = mData.size() * sizeof(GpuInstance);
    if (bytes == 0) {
        return;
    }
    if (stream.byteSize() < bytes) {
        // Room to grow into, so a view that sees a few more next frame reuses it.
        const std::size_t room = std::max(bytes, stream.byteSize() * 2);
        stream = gl::Buffer(nullptr, room, GL_DYNAMIC_STORAGE_BIT);
    }
    glNamedBufferSubData(stream.name(), 0, GLsizeiptr(bytes), mData.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, stream.name());
}

} // namespace cliphud
