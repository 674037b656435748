#pragma once
// The shadow maps of one frame on the GPU: a depth array texture with a layer per cascade and
// a depth atlas with a tile per spot light, both made only when a frame has such a view (and
// freed by release()), and the storage buffer of the records shaders/shadows.glsl reads. The
// depth passes draw GpuScene's draws (instanced and deformed ones alike) with a depth-only
// program, culled against each shadow view; blended and transmissive materials, points and
// lines cast none.

#include "render/gl/handle.h"
#include "render/gl/program.h"
#include "render/graph/frame_graph.h"
#include "render/scene/gpu_scene.h"
#include "render/scene/instance_culling.h"
#include "render/shadows/shadow_layout.h"

#include <cstddef>

namespace cliphud {

class ShadowMaps {
public:
    // Throws GlError when the device has fewer texture units than the forward pass needs.
    ShadowMaps();
    // Takes this frame's layout: (re)allocates the textures it needs, frees those it does not,
    // uploads the records. With `lod` (kept until the next prepare), the depth passes draw the
    // levels of detail it chose for the camera, so each shadow is its object's.
    void prepare(ShadowLayout layout, const LodSelection* lod = nullptr);
    // The depth passes, as "shadow-cascades" and "shadow-spots" (their textures live outside
    // the graph, so the passes are outputs).
    void addPasses(FrameGraph& graph, const Scene& scene, GpuScene& gpu, float depthBias,
                   const std::string& cascadesWhy, const std::string& spotsWhy);
    void renderCascades(const Scene& scene, GpuScene& gpu, float depthBias) const;
    void renderSpots(const Scene& scene, GpuScene& gpu, float depthBias) const;
    // Binds the records and both maps for the forward pass (a unit without a map gets none).
    void bind() const;
    static void unbind();
    void release();

    const ShadowLayout& layout() const { return mLayout; }
    GLuint cascadeTexture() const { return mCascades.get(); }
    GLuint atlasTexture() const { return mAtlas.get(); }
    std::size_t byteSize() const; // both maps and the records
    int textureCount() const { return (mCascades ? 1 : 0) + (mAtlas ? 1 : 0); }

private:
    void drawViews(const Scene& scene, GpuScene& gpu, const std::vector<ShadowView>& views,
                   GLuint texture, bool layered, float depthBias) const;
    gl::Program mDepth;
    // The views' visible instances, made and uploaded as the views are drawn.
    mutable VisibleInstances mVisible;
    mutable gl::Buffer mInstanceStream;
    ShadowLayout mLayout;
    const LodSelection* mLod = nullptr;
    gl::TextureHandle mCascades;
    int mCascadeSize = 0;
    int mCascadeLayers = 0;
    gl::TextureHandle mAtlas;
    glm::ivec2 mAtlasSize{0};
    gl::BufferHandle mRecords;
    std::size_t mRecordCapacity = 0;
    gl::FramebufferHandle mFramebuffer;
};

// Whether the device has the texture units the forward pass binds (FORWARD_UNITS_NEEDED);
// throws GlError naming the limit otherwise.
void requireForwardTextureUnits();

} // namespace cliphud
