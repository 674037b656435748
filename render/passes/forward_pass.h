#pragma once
// The forward pass: opaque and alpha-masked draws front to back, the sky where nothing was
// drawn, then alpha-blended draws back to front, into HDR colour + depth (+ view-space
// normal/roughness when a screen-space pass will read it), multisampled when MSAA is on.
// With transmission (a visible KHR_materials_transmission material), the forward pass stops
// after the sky; the transmission stage (addTransmission) draws the transmissive primitives
// back to front into the same targets, refracting the copy of the opaque colour, then the
// blended ones. Without the copy (the mirrored pass), transmissive primitives are blended.
// Nodes outside the view frustum are skipped when culling is on. Triangles, lines and points;
// an EXT_mesh_gpu_instancing node is one instanced draw per primitive (two when some of its
// instances are mirrored).

#include "render/camera.h"
#include "render/environment/environment_lighting.h"
#include "render/gl/program.h"
#include "render/graph/frame_graph.h"
#include "render/lighting/light_list.h"
#include "render/passes/light_cull_pass.h"
#include "render/scene/gpu_scene.h"
#include "render/scene/instance_culling.h"
#include "render/scene/scene.h"
#include "render/shadows/shadow_maps.h"

namespace cliphud {

struct ForwardOutputs {
    ResourceId colour = -1;
    ResourceId depth = -1;
    ResourceId normalRoughness = -1; // -1 unless requested
    // With normalRoughness only: the chroma of the specular weight (forward.frag). A target of
    // its own, not an encoding squeezed into normal+roughness, because those four channels are
    // full (two for the normal, roughness, the weight's size) and a 4-byte RGB10_A2 target only
    // in SSR frames is cheaper than widening normal+roughness in every one.
    ResourceId specularChroma = -1;
    // Deferred shading only (ForwardFrame::deferDirect): what deferred_lighting.comp lights the
    // pixels from (forward.frag's oSurfaceBase, oSurfaceShape, oSurfaceDepth).
    ResourceId surfaceBase = -1;
    ResourceId surfaceShape = -1;
    ResourceId surfaceDepth = -1;
};

struct ForwardFrame {
    const Scene* scene = nullptr;
    GpuScene* gpu = nullptr;
    Camera camera;
    float aspect = 1.0f;
    int width = 0;
    int height = 0;
    int samples = 1;
    bool culling = true;
    bool writeNormals = false;
    float roughnessCutoff = 0.3f;
    float pointSize = 1.0f; // pixels, of POINTS primitives
    // Planar reflection: the scene mirrored about y = mirrorHeight, clipped below the plane.
    bool mirrored = false;
    float mirrorHeight = 0.0f;
    // The transmission stage runs: transmissive and blended draws are left to it.
    bool transmission = false;
    // Deferred shading: opaque base-lobe pixels leave the punctual lights to deferred-lighting
    // and write their surface data (needs writeNormals); blended draws wait for forward-blend
    // (or the transmission stage). Single-sample only.
    bool deferDirect = false;
    // The scene's punctual lights, packed and uploaded for this frame.
    const LightBuffer* lights = nullptr;
    // This frame's shadow maps; null when no light casts (every light's record is then -1).
    const ShadowMaps* shadows = nullptr;
    // This view's light clusters (the light-cull pass ran for it); null: every pixel loops
    // over every light.
    const LightClusters* clusters = nullptr;
    // Image-based lighting and the background (null: none, as env.source=none).
    const EnvironmentLighting* environment = nullptr;
    EnvironmentOptions env;
};

struct CullResult {
    std::vector<int> visibleDraws; // indices into GpuScene::draws()
    std::vector<int> visibleMaterials;
    int culled = 0;
    // The instanced draws' visible instances (an instanced draw none of whose instances may be
    // seen is culled), and per GpuScene draw where they are (first -1: not instanced).
    VisibleInstances instances;
    std::vector<InstanceRange> ranges;
};

// Frustum culling on the CPU, done before the graph is built so the plan can use what is seen;
// with `lod`, only the levels of detail it chose are drawn.
CullResult cullDraws(const Scene& scene, const GpuScene& gpu, const glm::mat4& viewProj,
                     bool infiniteFar, bool enabled, const LodSelection* lod = nullptr);

// The sky the forward pass draws: gradient colours and the sun (the scene's first directional
// light, or its built-in sun).
struct SkyParameters {
    glm::vec3 zenith;
    glm::vec3 horizon;
    glm::vec3 sunDirection; // direction the light travels
    glm::vec3 sunRadiance;
};
SkyParameters skyParameters(const Scene& scene);

// The frame's punctual lights for a program that includes punctual_lights.glsl, shadows.glsl
// and light_clusters.glsl (the forward pass, deferred-lighting): the light buffer and count,
// the shadow maps and the view's clusters (or uClustered off); and their unbinding.
void bindPunctualLights(const gl::Program& program, const ForwardFrame& frame);
void unbindPunctualLights();

// The reflection about the horizontal plane y = height (its own inverse).
glm::mat4 mirrorAboutHeight(float height);

class ForwardPass {
public:
    ForwardPass();
    ForwardOutputs add(FrameGraph& graph, const ForwardFrame& frame, const CullResult& cull,
                       const std::string& reason, const std::string& passName = "forward");
    // The transmission stage ("transmission"): into `targets` (add's, frame.transmission on),
    // reading `sceneColour`, the copy of their colour (TransmissionCopyPass). Without a copy
    // (-1), "forward-blend": the blended draws alone, after deferred-lighting.
    void addTransmission(FrameGraph& graph, const ForwardFrame& frame, const CullResult& cull,
                         const ForwardOutputs& targets, ResourceId sceneColour,
                         const std::string& reason);

private:
    void draw(const ForwardFrame& frame, const CullResult& cull, GLuint framebuffer,
              bool withNormals);
    void drawTransmission(const ForwardFrame& frame, const CullResult& cull, GLuint framebuffer,
                          bool withNormals, GLuint sceneColour);
    // Attachments of the opaque draws, colour first (forward.frag's output locations).
    static std::vector<ResourceId> attachments(const ForwardOutputs& targets);
    gl::Program mMaterial;
    gl::Program mSky;
    gl::VertexArrayHandle mEmptyVao;
    gl::Buffer mInstanceStream; // the visible instances of the view being drawn
};

} // namespace cliphud
