#pragma once
// The instances of EXT_mesh_gpu_instancing draws that a view may see, compacted: each draw's
// instances whose world box meets the view's frustum, upright ones then mirrored ones as
// GpuScene keeps them, appended to one array that a pass uploads once and its vertex shader
// reads at uFirstInstance + gl_InstanceID. So a street's 2,000 cars cost a view the few
// hundred it sees, in its vertex work and in each shadow cascade, not all of them.
//
// Contract: a GL context is current for bind(). Ranges stay valid until clear().

#include "render/frustum.h"
#include "render/gl/buffer.h"
#include "render/scene/gpu_scene.h"
#include "render/scene/lod_selection.h"
#include "render/scene/scene.h"

#include <vector>

namespace cliphud {

struct InstanceRange {
    int first = -1; // into the array; -1: not an instanced draw
    int upright = 0;
    int mirrored = 0;
    int count() const { return upright + mirrored; }
};

class VisibleInstances {
public:
    // Appends the instances of `draw` (an instanced draw of gpu) that meet `frustum` (all of
    // them without one) and whose level of detail `lod` draws (all without one), and returns
    // where they are.
    InstanceRange add(const Scene& scene, const GpuScene& gpu, const GpuDraw& draw,
                      const Frustum* frustum, const LodSelection* lod = nullptr);
    void clear() { mData.clear(); }
    bool empty() const { return mData.empty(); }
    std::size_t count() const { return mData.size(); }

    // Uploads the array into `stream` (made again only when it must grow) and binds it as the
    // storage buffer at `binding`.
    void bind(gl::Buffer& stream, unsigned binding) const;

private:
    std::vector<GpuInstance> mData;
};

} // namespace cliphud
