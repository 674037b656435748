#pragma once
// The screen-space passes after the forward pass, all compute shaders (on the H100 the same
// screen loop ran 15-30x faster as compute than as a fragment shader):
//   MsaaResolvePass  multisampled colour/depth/normals -> single-sample (the closest depth by
//                    default, render.msaaDepth)
//   TonemapPass      HDR -> display RGBA8 (exposure, ACES fit, sRGB)
//   PresentPass      copies the display image into the output framebuffer

#include "render/gl/program.h"
#include "render/graph/frame_graph.h"
#include "render/options.h"

#include <glm/glm.hpp>

namespace cliphud {

struct ResolvedTargets {
    ResourceId colour = -1;
    ResourceId depth = -1; // R32F window depth
    ResourceId normalRoughness = -1;
    ResourceId specularChroma = -1; // with normalRoughness
};

class MsaaResolvePass {
public:
    ResolvedTargets add(FrameGraph& graph, ResourceId colour, ResourceId depth,
                        ResourceId normalRoughness, ResourceId specularChroma, int samples,
                        MsaaDepth depthMode, const std::string& reason);

private:
    gl::Program mWithNormals =
        gl::Program::compute("msaa_resolve.comp", "#define WITH_NORMALS 1\n");
    gl::Program mColourDepth = gl::Program::compute("msaa_resolve.comp");
};

class TonemapPass {
public:
    ResourceId add(FrameGraph& graph, ResourceId hdr, float exposure, const std::string& reason);

private:
    gl::Program mProgram = gl::Program::compute("tonemap.comp");
};

class PresentPass {
public:
    void add(FrameGraph& graph, ResourceId image, ResourceId output, const std::string& reason);
};

} // namespace cliphud
