#include "render/passes/light_cull_pass.h"

#include "render/log.h"
#include "shaders/forward_interface.h"
#include "shaders/light_cluster_interface.h"

#include <algorithm>
#include <string>

namespace cliphud {
namespace {

gl::BufferHandle makeBuffer(std::size_t bytes) {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    glNamedBufferStorage(name, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
    return gl::BufferHandle(name);
}

} // namespace

void LightClusters::prepare(const std::vector<GpuLight>& lights, const glm::mat4& view,
                            const glm::mat4& projection, bool orthographic, float zNear, float zFar,
                            glm::ivec2 viewport, const glm::ivec3& gridSize) {
    const std::vector<std::uint32_t> inView =
        lightsInView(lights, projection * view, !orthographic && zFar <= 0.0f);
    mGrid = clusterGridFor(lights, inView, view, projection, orthographic, zNear, zFar, gridSize);
    mView = view;
    mViewport = glm::max(viewport, glm::ivec2(1));
    mHead.clear();
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (int(lights[i].position.w) == 0) {
            mHead.push_back(std::uint32_t(i));
        }
    }
    mDirectional = std::uint32_t(mHead.size());
    mCandidates = int(inView.size());
    mHead.insert(mHead.end(), inView.begin(), inView.end());

    // What the last cull wanted, once the GPU has finished it: reading the counters before
    // then would stall the CPU on it, so a frame still in flight is read by a later frame.
    mDropped = 0;
    std::size_t wanted = 0;
    if (mGridBuffer && mFence && glClientWaitSync(mFence, 0, 0) != GL_TIMEOUT_EXPIRED) {
        glm::uvec4 header(0u);
        glGetNamedBufferSubData(mGridBuffer.get(), 0, sizeof header, &header);
        mDropped = header.y;
        wanted = header.x;
        glDeleteSync(mFence);
        mFence = nullptr;
    }
    if (mFence) {
        // Still running: the counters are reset below for this frame's cull all the same.
        glDeleteSync(mFence);
        mFence = nullptr;
    }
    const std::size_t everyLightEverywhere =
        std::size_t(mCandidates) * std::size_t(mGrid.clusters()) + mHead.size();
    std::size_t capacity = std::max<std::size_t>(
        1, std::min(everyLightEverywhere, std::max(mIndexCapacity, kInitialIndices)));
    if (mDropped > 0 && mIndexCapacity < kMaxIndices) {
        capacity = std::min(kMaxIndices, std::max(capacity, wanted + wanted / 4));
    }
    if (mDropped > 0 && !mWarned) {
        mWarned = true;
        logWarning("light-cull: the cluster light list was full (" + std::to_string(wanted) +
                   " indices wanted, room for " + std::to_string(mIndexCapacity) + "); " +
                   std::to_string(mDropped) + " light-cluster pairs dropped for one frame" +
                   (capacity > mIndexCapacity ? ", list grown to " + std::to_string(capacity)
                                              : std::string(", which is the most it grows to")));
    }
    capacity = std::max(capacity, mHead.size() + 1);
    if (!mIndexBuffer || capacity != mIndexCapacity) {
        mIndexCapacity = capacity;
        mIndexBuffer = makeBuffer(mIndexCapacity * sizeof(std::uint32_t));
    }
    const std::size_t gridBytes =
        sizeof(glm::uvec4) + std::size_t(mGrid.clusters()) * sizeof(glm::uvec2);
    if (!mGridBuffer || gridBytes != mGridBytes) {
        mGridBytes = gridBytes;
        mGridBuffer = makeBuffer(mGridBytes);
    }
    const glm::uvec4 header(std::uint32_t(mHead.size()), 0u, std::uint32_t(mIndexCapacity), 0u);
    glNamedBufferSubData(mGridBuffer.get(), 0, sizeof header, &header);
    if (!mHead.empty()) {
        glNamedBufferSubData(mIndexBuffer.get(), 0,
                             GLsizeiptr(mHead.size() * sizeof(std::uint32_t)), mHead.data());
    }
}

void LightClusters::add(FrameGraph& graph, const gl::Program& cull, const LightBuffer& lights,
                        const std::string& name, const std::string& reason) {
    graph.addPass(name, reason, [&](PassBuilder& b) {
        b.markOutput(); // buffers outside the graph, which the forward pass reads
        const gl::Program* program = &cull;
        const LightBuffer* buffer = &lights;
        return [this, program, buffer](PassContext&) { run(*program, *buffer); };
    });
}

LightClusters::~LightClusters() {
    if (mFence) {
        glDeleteSync(mFence);
    }
}

void LightClusters::run(const gl::Program& cull, const LightBuffer& lights) {
    cull.use();
    lights.bind(FORWARD_LIGHTS);
    cull.set("uCandidateFirst", int(mDirectional));
    cull.set("uCandidateCount", mCandidates);
    cull.set("uView", mView);
    cull.set("uInvProj", mGrid.inverseProjection);
    glUniform3i(glGetUniformLocation(cull.name(), "uGrid"), mGrid.size.x, mGrid.size.y,
                mGrid.size.z);
    cull.set("uDepthRange", glm::vec2(mGrid.nearDepth, mGrid.farDepth));
    cull.set("uOrthographic", mGrid.orthographic ? 1 : 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_GRID, mGridBuffer.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_INDICES, mIndexBuffer.get());
    const GLuint groups =
        GLuint((mGrid.clusters() + LIGHT_CLUSTER_GROUP - 1) / LIGHT_CLUSTER_GROUP);
    glDispatchCompute(groups, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    mFence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_GRID, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_INDICES, 0);
}

void LightClusters::bind(const gl::Program& forward) const {
    forward.set("uClustered", 1);
    glUniform3i(glGetUniformLocation(forward.name(), "uClusterGrid"), mGrid.size.x, mGrid.size.y,
                mGrid.size.z);
    forward.set("uClusterDepth", glm::vec2(mGrid.nearDepth, mGrid.farDepth));
    forward.set("uClusterViewport", glm::vec2(mViewport));
    forward.set("uDirectionalCount", int(mDirectional));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_GRID, mGridBuffer.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_INDICES, mIndexBuffer.get());
}

void LightClusters::readBack(std::vector<glm::uvec2>& cells,
                             std::vector<std::uint32_t>& indices) const {
    cells.assign(std::size_t(mGrid.clusters()), glm::uvec2(0u));
    indices.assign(mIndexCapacity, 0u);
    glGetNamedBufferSubData(mGridBuffer.get(), sizeof(glm::uvec4),
                            GLsizeiptr(cells.size() * sizeof(glm::uvec2)), cells.data());
    glGetNamedBufferSubData(mIndexBuffer.get(), 0,
                            GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data());
}

LightCullPass::LightCullPass() : mProgram(gl::Program::compute("light_cull.comp")) {}

} // namespace cliphud
