#include "render/passes/deferred_lighting_pass.h"

#include "render/passes/compute_dispatch.h"
#include "shaders/forward_interface.h"

namespace cliphud {

void DeferredLightingPass::add(FrameGraph& graph, const ForwardFrame& frame,
                               const ForwardOutputs& targets, const std::string& reason) {
    graph.addPass("deferred-lighting", reason, [&](PassBuilder& b) {
        b.read(targets.surfaceDepth);
        b.read(targets.normalRoughness);
        b.read(targets.surfaceBase);
        b.read(targets.surfaceShape);
        b.write(targets.colour);
        const ForwardOutputs t = targets;
        const ForwardFrame f = frame;
        const gl::Program* program = &mProgram;
        return [t, f, program](PassContext& ctx) {
            const glm::mat4 view = f.camera.view();
            const glm::mat4 proj = f.camera.projection(f.aspect);
            program->use();
            program->set("uEye", f.camera.eye);
            program->set("uOrthographic", f.camera.orthographic ? 1 : 0);
            program->set("uTowardEye", f.camera.backward());
            program->set("uInvView", glm::inverse(view));
            program->set("uInvProj", glm::inverse(proj));
            bindPunctualLights(*program, f);
            glBindTextureUnit(DEFERRED_IN_DEPTH, ctx.texture(t.surfaceDepth));
            glBindTextureUnit(DEFERRED_IN_NORMAL, ctx.texture(t.normalRoughness));
            glBindTextureUnit(DEFERRED_IN_BASE, ctx.texture(t.surfaceBase));
            glBindTextureUnit(DEFERRED_IN_SHAPE, ctx.texture(t.surfaceShape));
            glBindImageTexture(DEFERRED_OUT_COLOUR, ctx.texture(t.colour), 0, GL_FALSE, 0,
                               GL_READ_WRITE, GL_RGBA16F);
            dispatchOver(f.width, f.height);
            unbindUnits(DEFERRED_IN_UNITS);
            unbindPunctualLights();
        };
    });
}

} // namespace cliphud
