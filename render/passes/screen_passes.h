#pragma once
// The screen-space passes after the forward pass, all compute shaders (on the H100 the same
// screen loop ran 15-30x faster as compute than as a fragment shader, see TOOLCHAIN.md):
//   MsaaResolvePass  multisampled colour/depth/normals -> single-sample (closest-depth rule)
//   SsrPass          screen-space reflections on reflective pixels (the seed's linear march)
//   TonemapPass      HDR -> display RGBA8 (exposure, ACES fit, sRGB)
//   PresentPass      copies the display image into the output framebuffer

#include "render/gl/program.h"
#include "render/graph/frame_graph.h"
#include "render/settings.h"

#include <glm/glm.hpp>

namespace cliphud {

struct ResolvedTargets {
    ResourceId colour = -1;
    ResourceId depth = -1; // R32F window depth
    ResourceId normalRoughness = -1;
};

class MsaaResolvePass {
public:
    ResolvedTargets add(FrameGraph& graph, ResourceId colour, ResourceId depth,
                        ResourceId normalRoughness, int samples, const std::string& reason);

private:
    gl::Program mWithNormals =
        gl::Program::compute("msaa_resolve.comp", "#define WITH_NORMALS 1\n");
    gl::Program mColourDepth = gl::Program::compute("msaa_resolve.comp");
};

struct SsrParameters {
    int maxSteps = 64;
    float stepSize = 0.5f;
    float thickness = 0.6f;
    float maxDistance = 120.0f;
    float edgeFade = 0.12f;
    float facingFade = 0.3f;
    float intensity = 1.0f;
    float roughnessCutoff = 0.3f;
    static SsrParameters fromSettings(const Settings& s);
};

class SsrPass {
public:
    ResourceId add(FrameGraph& graph, ResourceId colour, ResourceId depth,
                   ResourceId normalRoughness, const glm::mat4& proj, const SsrParameters& params,
                   const std::string& reason);

private:
    gl::Program mLinear = gl::Program::compute("ssr_linear.comp");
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
