#include "render/scene/gpu_scene.h"

#include <cstddef>

namespace cliphud {

GpuScene::GpuScene(const Scene& scene) {
    // Primitive indices per mesh, so nodes sharing a mesh share its buffers.
    std::vector<std::vector<int>> meshPrimitives(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        for (const Primitive& prim : scene.meshes[m].primitives) {
            GpuPrimitive gpu;
            gpu.vertices = gl::Buffer(prim.vertices.data(), prim.vertices.size() * sizeof(Vertex));
            gpu.indexed = !prim.indices.empty();
            gpu.count = GLsizei(gpu.indexed ? prim.indices.size() : prim.vertices.size());
            GLuint vao = 0;
            glCreateVertexArrays(1, &vao);
            gpu.vao = gl::VertexArrayHandle(vao);
            glVertexArrayVertexBuffer(vao, 0, gpu.vertices.name(), 0, sizeof(Vertex));
            glEnableVertexArrayAttrib(vao, 0);
            glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
            glVertexArrayAttribBinding(vao, 0, 0);
            glEnableVertexArrayAttrib(vao, 1);
            glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
            glVertexArrayAttribBinding(vao, 1, 0);
            if (gpu.indexed) {
                gpu.indices =
                    gl::Buffer(prim.indices.data(), prim.indices.size() * sizeof(std::uint32_t));
                glVertexArrayElementBuffer(vao, gpu.indices.name());
            }
            meshPrimitives[m].push_back(int(mPrimitives.size()));
            mPrimitives.push_back(std::move(gpu));
        }
    }
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        int mesh = scene.nodes[n].mesh;
        if (mesh < 0) {
            continue;
        }
        const Mesh& m = scene.meshes[std::size_t(mesh)];
        for (std::size_t p = 0; p < m.primitives.size(); ++p) {
            mDraws.push_back(
                {meshPrimitives[std::size_t(mesh)][p], m.primitives[p].material, int(n)});
        }
    }
}

} // namespace cliphud
