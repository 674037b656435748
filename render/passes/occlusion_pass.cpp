#include "render/passes/occlusion_pass.h"
#include "shaders/screen_interface.h"

#include <algorithm>

namespace cliphud {

OcclusionPass::OcclusionPass() : mProgram(gl::Program::compute("marker_occlusion.comp")) {}

void OcclusionPass::ensureCapacity(std::size_t probes) {
    if (probes <= mCapacity) {
        return;
    }
    // Grow by doubling so a growing live feed does not reallocate every frame.
    mCapacity = std::max<std::size_t>(probes, mCapacity * 2);
    GLuint names[2] = {0, 0};
    glCreateBuffers(2, names);
    mProbes = gl::BufferHandle(names[0]);
    mResults = gl::BufferHandle(names[1]);
    glNamedBufferStorage(names[0], GLsizeiptr(mCapacity * sizeof(OcclusionProbe)), nullptr,
                         GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferStorage(names[1], GLsizeiptr(mCapacity * sizeof(std::uint32_t)), nullptr, 0);
}

void OcclusionPass::add(FrameGraph& graph, ResourceId depth, const glm::mat4& projection,
                        const std::vector<OcclusionProbe>& probes,
                        std::vector<std::uint8_t>& results, const std::string& reason) {
    graph.addPass("overlay-occlusion", reason, [&](PassBuilder& b) {
        b.read(depth);
        b.markOutput(); // its output is the results vector, which the graph cannot see
        const glm::mat4 invProj = glm::inverse(projection);
        const std::vector<OcclusionProbe>* in = &probes;
        std::vector<std::uint8_t>* out = &results;
        return [this, depth, invProj, in, out](PassContext& ctx) {
            const std::size_t n = in->size();
            out->assign(n, 0);
            if (n == 0) {
                return;
            }
            ensureCapacity(n);
            glNamedBufferSubData(mProbes.get(), 0, GLsizeiptr(n * sizeof(OcclusionProbe)),
                                 in->data());
            mProgram.use();
            mProgram.set("uCount", int(n));
            mProgram.set("uInvProj", invProj);
            glBindTextureUnit(OCCLUSION_IN_DEPTH, ctx.texture(depth));
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OCCLUSION_PROBES, mProbes.get());
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OCCLUSION_RESULTS, mResults.get());
            glDispatchCompute(GLuint((n + 63) / 64), 1, 1);
            glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
            std::vector<std::uint32_t> flags(n);
            glGetNamedBufferSubData(mResults.get(), 0, GLsizeiptr(n * sizeof(std::uint32_t)),
                                    flags.data());
            for (std::size_t i = 0; i < n; ++i) {
                (*out)[i] = flags[i] ? 1 : 0;
            }
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OCCLUSION_PROBES, 0);
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, OCCLUSION_RESULTS, 0);
            glBindTextureUnit(OCCLUSION_IN_DEPTH, 0);
        };
    });
}

} // namespace cliphud
