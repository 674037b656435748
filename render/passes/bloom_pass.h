#pragma once
// bloom: the glow round bright lights, between the HDR composite (forward, resolve, SSR) and
// the tone map, in compute (shaders/bloom.comp): the light above a soft-knee threshold, blurred
// down a half-resolution mip chain (Jimenez 2014: 13-tap down, 3x3 tent up) and added back,
// times bloom.intensity, to the HDR colour. Exists only in a frame whose plan runs it
// (bloom.enabled=on, or auto with a scene whose extras ask for it): its two targets, the chain
// and the bloomed colour, are allocated for those frames only.

#include "render/gl/program.h"
#include "render/graph/frame_graph.h"
#include "render/options.h"

namespace cliphud {

class BloomPass {
public:
    BloomPass();
    // Levels of the chain for a width x height colour: bloom.mips, fewer where the half-size
    // level would halve below 1 texel.
    static int levelCount(int width, int height, int mips);
    // Adds the pass reading `hdr` (single-sample); returns "bloomed colour" (RGBA16F, its size).
    ResourceId add(FrameGraph& graph, ResourceId hdr, const BloomOptions& options,
                   const std::string& reason);

private:
    gl::Program mProgram = gl::Program::compute("bloom.comp");
    // Bilinear, clamped to the edge: bound to the units the pass samples while it runs, so the
    // filtering is the pass's own whatever state the textures (others' targets) carry.
    gl::SamplerHandle mSampler;
};

} // namespace cliphud
