#include "render/passes/transmission_copy_pass.h"

#include "render/passes/compute_dispatch.h"
#include "shaders/screen_interface.h"

#include <algorithm>
#include <cmath>

namespace cliphud {

int TransmissionCopyPass::levelCount(int width, int height) {
    return 1 + int(std::floor(std::log2(double(std::max({width, height, 1})))));
}

ResourceId TransmissionCopyPass::add(FrameGraph& graph, ResourceId colour,
                                     const std::string& reason) {
    ResourceId out = -1;
    graph.addPass("transmission-copy", reason, [&](PassBuilder& b) {
        b.read(colour);
        const TextureDesc source = b.desc(colour);
        TextureDesc copy{GL_RGBA16F, source.width, source.height, 1,
                         levelCount(source.width, source.height)};
        out = b.create("scene colour", copy);
        const ResourceId o = out;
        const gl::Program* single = &mSingle;
        const gl::Program* multisampled = &mMultisampled;
        return [=](PassContext& ctx) {
            const GLuint target = ctx.texture(o);
            const TextureDesc d = ctx.desc(o);
            const bool ms = source.samples > 1;
            const gl::Program* first = ms ? multisampled : single;
            first->use();
            first->set("uSourceLevel", -1);
            first->set("uSourceSize", glm::ivec2(d.width, d.height));
            if (ms) {
                first->set("uSamples", source.samples);
            }
            glBindTextureUnit(TRANSMISSION_COPY_IN, ctx.texture(colour));
            glBindImageTexture(TRANSMISSION_COPY_OUT, target, 0, GL_FALSE, 0, GL_WRITE_ONLY,
                               GL_RGBA16F);
            dispatchOver(d.width, d.height);
            // Each level from the one below it; a level's reads and the next one's writes never
            // meet, and the barrier after each dispatch orders them.
            single->use();
            glBindTextureUnit(TRANSMISSION_COPY_IN, target);
            int w = d.width;
            int h = d.height;
            for (int level = 1; level < d.levels; ++level) {
                single->set("uSourceLevel", level - 1);
                single->set("uSourceSize", glm::ivec2(w, h));
                w = std::max(1, w / 2);
                h = std::max(1, h / 2);
                glBindImageTexture(TRANSMISSION_COPY_OUT, target, level, GL_FALSE, 0, GL_WRITE_ONLY,
                                   GL_RGBA16F);
                dispatchOver(w, h);
            }
            unbindUnits(1);
            glTextureParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTextureParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTextureParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTextureParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        };
    });
    return out;
}

} // namespace cliphud
