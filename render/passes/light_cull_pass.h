#pragma once
// The light-cull pass (and light-cull-planar, for the mirrored view): a compute pass that sorts
// the frame's point and spot lights into the clusters of one view (light_clusters.h,
// shaders/light_cull.comp), so the forward pass shades each pixel with only the lights that
// can reach it, plus the directional lights, which are never culled. It exists only in a frame
// whose plan runs it: the renderer makes it on the first such frame, and it holds its buffers
// (the cluster grid and the index list) until the renderer drops it.
//
// The index list is sized from the light and cluster counts (every light in every cluster, at
// most kInitialIndices to start). A frame whose clusters want more gets what is left, the rest
// counted as dropped: a later frame reads the count back (the first whose start finds that cull
// finished, so the CPU never waits on the GPU for it), logs it once and grows the list (at most
// kMaxIndices). The cull never writes out of bounds.

#include "render/gl/handle.h"
#include "render/gl/program.h"
#include "render/graph/frame_graph.h"
#include "render/lighting/light_clusters.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cliphud {

// The clusters of one view as the forward pass reads them.
class LightClusters {
public:
    LightClusters() = default;
    ~LightClusters();
    LightClusters(const LightClusters&) = delete;
    LightClusters& operator=(const LightClusters&) = delete;

    static constexpr std::size_t kInitialIndices = std::size_t(1) << 20; // 4 MiB
    static constexpr std::size_t kMaxIndices = std::size_t(1) << 24;     // 64 MiB

    // Plans the grid for this view and uploads what the cull starts from (the directional
    // lights' indices, the counters). `lights` must stay as uploaded until run() is done.
    void prepare(const std::vector<GpuLight>& lights, const glm::mat4& view,
                 const glm::mat4& projection, bool orthographic, float zNear, float zFar,
                 glm::ivec2 viewport, const glm::ivec3& gridSize);
    // Adds the cull to the graph as pass `name`, reading `lights` (the upload of prepare's).
    void add(FrameGraph& graph, const gl::Program& cull, const LightBuffer& lights,
             const std::string& name, const std::string& reason);
    // Binds the buffers and sets the forward program's uniforms (light_clusters.glsl).
    void bind(const gl::Program& forward) const;

    const ClusterGrid& grid() const { return mGrid; }
    std::size_t byteSize() const { return mGridBytes + mIndexCapacity * sizeof(std::uint32_t); }
    // Indices the last frame read back wanted but could not store (0: none dropped).
    std::size_t droppedLastFrame() const { return mDropped; }
    std::size_t indexCapacity() const { return mIndexCapacity; }
    // Reads the grid back (tests): per cluster (offset, count), then the index list.
    void readBack(std::vector<glm::uvec2>& cells, std::vector<std::uint32_t>& indices) const;

private:
    void run(const gl::Program& cull, const LightBuffer& lights);
    ClusterGrid mGrid;
    glm::mat4 mView{1.0f};
    glm::ivec2 mViewport{1, 1};
    int mCandidates = 0; // point and spot lights in view, listed after the directional ones
    gl::BufferHandle mGridBuffer;
    gl::BufferHandle mIndexBuffer;
    std::size_t mGridBytes = 0;
    std::size_t mIndexCapacity = 0;
    std::uint32_t mDirectional = 0;
    std::size_t mDropped = 0;
    GLsync mFence = nullptr; // the last cull's end: its counters can be read without a stall
    bool mWarned = false;
    // This frame's head of the index list: the directional lights, then the candidates.
    std::vector<std::uint32_t> mHead;
};

// The cull's program and the views' clusters: the main view's, and the mirrored view's when
// forward-planar runs with light-cull-planar.
class LightCullPass {
public:
    LightCullPass();
    const gl::Program& program() const { return mProgram; }
    LightClusters& main() { return mMain; }
    LightClusters& planar() { return mPlanar; }

private:
    gl::Program mProgram;
    LightClusters mMain;
    LightClusters mPlanar;
};

} // namespace cliphud
