#pragma once
// The GPU copy of a Scene: one vertex array per primitive, textures for the images (made on
// first use in the colour space a material asks for: sRGB for base colour and emissive, linear
// for the rest), sampler objects, the instance matrices of EXT_mesh_gpu_instancing nodes (one
// storage buffer, made only when some node has instances), and the list of draws (primitive,
// material, node, instances). Built once per loaded scene; world matrices are read from the
// Scene every frame, so animation needs no re-upload.

#include "render/gl/buffer.h"
#include "render/gl/handle.h"
#include "render/scene/gpu_deformation.h"
#include "render/scene/scene.h"

#include <map>
#include <memory>
#include <vector>

namespace cliphud {

struct GpuPrimitive {
    gl::VertexArrayHandle vao;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei count = 0;          // indices, or vertices when not indexed
    GLenum mode = GL_TRIANGLES; // GL_POINTS, GL_LINES (strips and loops unrolled) or triangles
    bool indexed = false;
    bool hasTangents = false;
    bool unlit = false; // points and lines without normals: base colour + emissive, no lighting
};

// One instance in the storage buffer forward.vert reads (std430): the instance's matrix, and
// the matrix for its normals (its cofactors, signed so that a mirrored instance's normals turn
// with it as the inverse transpose would turn them; defined where the inverse is not).
struct GpuInstance {
    glm::mat4 model;
    glm::mat4 normal; // upper 3 x 3 used
};

struct GpuDraw {
    int primitive = 0; // into GpuScene::primitives
    int material = -1;
    int node = 0;          // into Scene::nodes, for the world matrix
    int meshPrimitive = 0; // index within its mesh, for its bounds
    // EXT_mesh_gpu_instancing: the node's instances in GpuScene::instanceBuffer() from
    // `firstInstance` on, the `upright` ones (positive determinant) first, then the `mirrored`
    // ones, each group one instanced draw with its own front face. -1: not instanced.
    int firstInstance = -1;
    int upright = 0;
    int mirrored = 0;
    int deformed = -1;       // into GpuDeformation::draws when skinned or morphed
    bool worldSpace = false; // its vertices are in world space (skinned): no model matrix
};

// A vertex array of Vertex attributes (locations 0-5) over `vertices`, indexed by `indices`
// (0: not indexed).
gl::VertexArrayHandle makeVertexArray(GLuint vertices, GLuint indices);

class GpuScene {
public:
    explicit GpuScene(const Scene& scene);
    ~GpuScene();
    GpuScene(const GpuScene&) = delete;
    GpuScene& operator=(const GpuScene&) = delete;

    const std::vector<GpuPrimitive>& primitives() const { return mPrimitives; }
    const std::vector<GpuDraw>& draws() const { return mDraws; }
    // The instance storage buffer; 0 when no node has instances (nothing was allocated).
    GLuint instanceBuffer() const { return mInstances.name(); }
    std::size_t instanceBytes() const { return mInstances.byteSize(); }
    // The same instances on the CPU, for the views that cull them (instance_culling.h).
    const std::vector<GpuInstance>& instanceData() const { return mInstanceData; }
    // Takes each draw's material from its primitive again (after Scene::selectVariant).
    void updateMaterials();
    // The vertex array a draw reads: the deform pass's output for a deformed draw.
    GLuint vertexArray(const GpuDraw& draw) const;
    // Skins and morph targets; null for a scene without them.
    const GpuDeformation* deformation() const { return mDeformation.get(); }

    // Texture for image `index` (mipmapped), or 0 for none/invalid. Made on first request.
    GLuint texture(int image, bool srgb);
    GLuint sampler(int index) const; // -1: the default (linear, mipmapped, repeat)
    std::size_t textureBytes() const { return mTextureBytes; }

private:
    const Scene& mScene;
    std::vector<GpuPrimitive> mPrimitives;
    std::vector<GpuDraw> mDraws;
    gl::Buffer mInstances;
    std::vector<GpuInstance> mInstanceData;
    std::unique_ptr<GpuDeformation> mDeformation;
    std::map<std::pair<int, bool>, gl::TextureHandle> mTextures;
    std::vector<GLuint> mSamplers; // [0] is the default
    std::size_t mTextureBytes = 0;
};

} // namespace cliphud
