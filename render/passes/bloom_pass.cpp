#include "render/passes/bloom_pass.h"

#include "render/passes/compute_dispatch.h"
#include "shaders/screen_interface.h"

#include <algorithm>

namespace cliphud {

BloomPass::BloomPass() {
    GLuint sampler = 0;
    glCreateSamplers(1, &sampler);
    mSampler = gl::SamplerHandle(sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

int BloomPass::levelCount(int width, int height, int mips) {
    int levels = 1;
    int side = std::max(1, std::min(width, height) / 2);
    while (levels < mips && side >= 2) {
        side /= 2;
        ++levels;
    }
    return levels;
}

ResourceId BloomPass::add(FrameGraph& graph, ResourceId hdr, const BloomOptions& options,
                          const std::string& reason) {
    ResourceId out = -1;
    graph.addPass("bloom", reason, [&](PassBuilder& b) {
        b.read(hdr);
        const TextureDesc source = b.desc(hdr);
        const TextureDesc chainDesc{GL_RGBA16F, std::max(1, source.width / 2),
                                    std::max(1, source.height / 2), 1,
                                    levelCount(source.width, source.height, options.mips)};
        const ResourceId chain = b.create("bloom chain", chainDesc);
        out = b.create("bloomed colour", {GL_RGBA16F, source.width, source.height, 1, 1});
        const ResourceId o = out;
        const gl::Program* program = &mProgram;
        const GLuint sampler = mSampler.get();
        const BloomOptions opts = options;
        return [=](PassContext& ctx) {
            const GLuint levels = ctx.texture(chain);
            const int count = ctx.desc(chain).levels;
            auto levelSize = [&](int level, int& w, int& h) {
                w = std::max(1, chainDesc.width >> level);
                h = std::max(1, chainDesc.height >> level);
            };
            program->use();
            glBindSampler(BLOOM_IN_SOURCE, sampler);
            program->set("uThreshold", opts.threshold);
            program->set("uKnee", opts.knee);
            // Down: level 0 from the colour (thresholded), each level from the one below.
            for (int level = 0; level < count; ++level) {
                program->set("uStage", level == 0 ? BLOOM_STAGE_PREFILTER : BLOOM_STAGE_DOWN);
                program->set("uSourceLevel", level == 0 ? 0 : level - 1);
                glBindTextureUnit(BLOOM_IN_SOURCE, level == 0 ? ctx.texture(hdr) : levels);
                glBindImageTexture(BLOOM_OUT, levels, level, GL_FALSE, 0, GL_WRITE_ONLY,
                                   GL_RGBA16F);
                int w = 0;
                int h = 0;
                levelSize(level, w, h);
                dispatchOver(w, h);
            }
            // Up: from the top, each level adds the tent of the one above it.
            program->set("uStage", BLOOM_STAGE_UP);
            glBindTextureUnit(BLOOM_IN_SOURCE, levels);
            for (int level = count - 2; level >= 0; --level) {
                program->set("uSourceLevel", level + 1);
                glBindImageTexture(BLOOM_OUT, levels, level, GL_FALSE, 0, GL_READ_WRITE,
                                   GL_RGBA16F);
                int w = 0;
                int h = 0;
                levelSize(level, w, h);
                dispatchOver(w, h);
            }
            // Level 0 now sums every level, each with the thresholded light's mean: divided by
            // their count, the glow adds that light once, times the intensity.
            program->set("uStage", BLOOM_STAGE_COMPOSITE);
            program->set("uSourceLevel", 0);
            program->set("uIntensity", opts.intensity / float(count));
            glBindTextureUnit(BLOOM_IN_HDR, ctx.texture(hdr));
            glBindImageTexture(BLOOM_OUT, ctx.texture(o), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                               GL_RGBA16F);
            dispatchOver(source.width, source.height);
            glBindSampler(BLOOM_IN_SOURCE, 0);
            unbindUnits(BLOOM_IN_UNITS);
        };
    });
    return out;
}

} // namespace cliphud
