#pragma once
// The GPU copy of a Scene's geometry: one vertex array per primitive, and the list of draws
// (primitive, material, world matrix) in node order. Built once per loaded scene.

#include "render/gl/buffer.h"
#include "render/gl/handle.h"
#include "render/scene/scene.h"

#include <vector>

namespace cliphud {

struct GpuPrimitive {
    gl::VertexArrayHandle vao;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei count = 0; // indices, or vertices when not indexed
    bool indexed = false;
};

struct GpuDraw {
    int primitive = 0; // into GpuScene::primitives
    int material = -1;
    int node = 0; // into Scene::nodes, for the world matrix
};

class GpuScene {
public:
    explicit GpuScene(const Scene& scene);

    const std::vector<GpuPrimitive>& primitives() const { return mPrimitives; }
    const std::vector<GpuDraw>& draws() const { return mDraws; }

private:
    std::vector<GpuPrimitive> mPrimitives;
    std::vector<GpuDraw> mDraws;
};

} // namespace cliphud
