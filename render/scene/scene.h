#pragma once
// The CPU-side scene the renderer draws: meshes, PBR materials with textures, a node hierarchy,
// cameras, punctual lights, node animations and our own per-node data from glTF extras. Filled
// by the glTF importer or by the built-in scene; plain data, no GL.
//
// Node order: parents come before their children, so one forward sweep resolves world matrices.
// Every index (mesh, material, image, node, ...) is checked by whoever fills the scene; -1 means
// "none" wherever an index is optional.
//
// Skins and morph targets (deformation.h keeps them current): a skinned node's vertices are
// moved to world space by its skin's joint matrices, so its own world matrix is not applied;
// a morphed node's vertices get its weights times the targets' deltas first.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace cliphud {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f}; // xyz tangent, w bitangent sign (glTF)
    glm::vec2 uv0{0.0f};
    glm::vec2 uv1{0.0f};
    glm::vec4 colour{1.0f}; // COLOR_0, linear RGBA, multiplied into the base colour
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool empty = true;
    void add(const glm::vec3& p);
    void add(const Bounds& b);
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    float radius() const { return empty ? 0.0f : glm::length(max - min) * 0.5f; }
    // The bounds of this box after `m` (all eight corners transformed).
    Bounds transformed(const glm::mat4& m) const;
};

// One morph target of a primitive: deltas added to the base attributes, times the node's weight
// for this target. Each list is empty when the target leaves that attribute alone, else holds
// one delta per vertex.
struct MorphTarget {
    std::vector<glm::vec3> position;
    std::vector<glm::vec3> normal;
    std::vector<glm::vec3> tangent; // xyz only: the bitangent sign is not morphed
    Bounds positionDeltas;          // the box of the position deltas and zero
};

// JOINTS_n / WEIGHTS_n of one vertex: four joints (indices into the node's Skin::joints) and
// their weights. Weights of all of a vertex's sets sum to 1.
struct JointInfluence {
    glm::uvec4 joints{0u};
    glm::vec4 weights{0.0f};
};

enum class PrimitiveMode { Triangles, Points, Lines }; // strips and fans become Triangles

// KHR_materials_variants: the material a primitive takes in one variant of the file.
struct VariantMapping {
    int variant = 0;  // into Scene::variants
    int material = 0; // into Scene::materials
};

struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;            // empty means non-indexed
    int material = -1;                             // -1: the glTF default material
    PrimitiveMode mode = PrimitiveMode::Triangles; // strips and fans are converted to triangles
    bool hasTangents = false; // false: no normal mapping (glTF import: gltf_tangents.h)
    // false: the file gave no NORMAL. Triangles get computed normals; points and lines are
    // drawn unlit, as the glTF spec says.
    bool hasNormals = true;
    // KHR_materials_variants: the material of each variant that names one, and the file's own
    // `material`, which `material` goes back to for the others (Scene::selectVariant).
    std::vector<VariantMapping> variantMaterials; // empty: the primitive has no variants
    int defaultMaterial = -1;
    Bounds bounds; // in the mesh's own space
    // Skinning: `skinSets` (0, 1 or 2) influences per vertex, vertex-major (vertex v's set s is
    // influences[v * skinSets + s]), and per joint index the bind-pose box of the vertices it
    // moves (empty for a joint that moves none): the conservative bounds of the skinned mesh.
    int skinSets = 0;
    std::vector<JointInfluence> influences;
    std::vector<Bounds> jointBounds;
    std::vector<MorphTarget> targets;

    void updateBounds();
    // One more than the largest joint index a weighted vertex refers to.
    std::size_t jointsUsed() const { return jointBounds.size(); }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
    std::vector<float> weights; // default morph weights, one per target (all primitives alike)
    std::size_t targetCount() const {
        return primitives.empty() ? 0 : primitives.front().targets.size();
    }
};

// A glTF skin: the joints (Scene::nodes indices, -1 for a node outside the scene), each one's
// inverse bind matrix, and this frame's joint matrices world(joint) * inverseBind, which take
// a bind-pose vertex to world space.
struct Skin {
    std::string name;
    std::vector<int> joints;
    std::vector<glm::mat4> inverseBind;
    int skeleton = -1; // the common root the file names, -1 when it names none
    std::vector<glm::mat4> jointMatrices;
};

// Decoded 8-bit RGBA pixels of one glTF image, rows top to bottom.
struct ImageData {
    std::string name;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

// glTF sampler, with glTF's (= OpenGL's) enum values; 0 means "not given".
struct SamplerInfo {
    int magFilter = 0;
    int minFilter = 0;
    int wrapS = 10497; // GL_REPEAT
    int wrapT = 10497;
};

struct TextureRef {
    int image = -1;   // into Scene::images; -1: no texture
    int sampler = -1; // into Scene::samplers; -1: default sampler (linear, repeat)
    int texCoord = 0; // 0 or 1
    // KHR_texture_transform, applied as uv' = offset + rotate(rotation) * (scale * uv).
    glm::vec2 offset{0.0f};
    glm::vec2 scale{1.0f};
    float rotation = 0.0f;
    bool valid() const { return image >= 0; }
    // The transform above as a 3x3 on homogeneous uv (T * R * S), as the shaders apply it.
    glm::mat3 uvTransform() const;
};

enum class AlphaMode { Opaque, Mask, Blend };

// KHR_materials_transmission with KHR_materials_volume: light let through the surface (glass),
// refracted through a volume `thickness` deep (mesh units, along the normal; 0: thin-walled, no
// offset) and absorbed on the way (Beer-Lambert: attenuationColour is what is left after
// attenuationDistance, world units).
struct Transmission {
    float factor = 0.0f; // 0: opaque; the share of the dielectric's diffuse it replaces
    TextureRef texture;  // R times factor
    float thickness = 0.0f;
    TextureRef thicknessTexture; // G times thickness
    float attenuationDistance = std::numeric_limits<float>::infinity();
    glm::vec3 attenuationColour{1.0f};
    bool transmits() const { return factor > 0.0f; }
};

// KHR_materials_clearcoat: a clear dielectric GGX layer (F0 0.04) over the base, as on car
// paint. factor 0: no layer (the default).
struct Clearcoat {
    float factor = 0.0f;
    TextureRef texture; // R times factor
    float roughness = 0.0f;
    TextureRef roughnessTexture; // G times roughness
    TextureRef normalTexture;    // none: the layer follows the geometry, not the base's normal map
    float normalScale = 1.0f;
    bool enabled() const { return factor > 0.0f; }
};

// KHR_materials_specular: scales the dielectric F0 (with ior) by colour and both F0 and F90 by
// factor. Absent: F0 from ior alone, F90 1.
struct SpecularLayer {
    bool present = false;
    float factor = 1.0f;
    TextureRef texture; // A times factor
    glm::vec3 colour{1.0f};
    TextureRef colourTexture; // sRGB, RGB times colour
};

// KHR_materials_sheen: a Charlie sheen lobe (cloth, velvet, dust) over the base. Black colour:
// none (the default).
struct Sheen {
    glm::vec3 colour{0.0f};
    TextureRef colourTexture; // sRGB, RGB times colour
    float roughness = 0.0f;
    TextureRef roughnessTexture; // A times roughness
    bool enabled() const { return colour.r > 0.0f || colour.g > 0.0f || colour.b > 0.0f; }
};

// KHR_materials_pbrSpecularGlossiness, shaded as that extension says: F0 is the specular colour,
// the diffuse colour is the base colour (diffuseFactor and diffuseTexture land in baseColor and
// baseColorTexture) times 1 - max(specular), roughness is 1 - glossiness.
struct SpecularGlossiness {
    bool present = false;
    glm::vec3 specular{1.0f};
    float glossiness = 1.0f;
    TextureRef texture; // sRGB specular (RGB), linear glossiness (A)
};

// glTF metallic-roughness material, with the extensions we read.
struct Material {
    std::string name;
    glm::vec4 baseColor{1.0f};
    float metallic = 1.0f;
    float roughness = 1.0f;
    glm::vec3 emissive{0.0f};
    float emissiveStrength = 1.0f; // KHR_materials_emissive_strength
    float ior = 1.5f;              // KHR_materials_ior: sets the dielectric F0, (ior-1)^2/(ior+1)^2
    TextureRef baseColorTexture;   // sRGB
    TextureRef metallicRoughnessTexture;
    TextureRef normalTexture;
    float normalScale = 1.0f;
    TextureRef occlusionTexture;
    float occlusionStrength = 1.0f;
    TextureRef emissiveTexture; // sRGB
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false; // KHR_materials_unlit: base colour only, no light, never reflects
    Clearcoat clearcoat;
    SpecularLayer specular;
    Sheen sheen;
    SpecularGlossiness specularGlossiness;
    // From extras {"cliphud": {"reflective": true|false}}: forces screen-space reflections on
    // or off for this material regardless of its roughness. Empty: decided by roughness.
    std::optional<bool> reflective;
    Transmission transmission;
};

// The glTF material extensions that shape `m`, by name (KHR_materials_clearcoat, ...), in a
// fixed order; those at values that change nothing (ior 1.5, a clear coat of factor 0) are left
// out.
std::vector<std::string> materialExtensions(const Material& m);

struct CameraInfo {
    std::string name;
    bool perspective = true;
    float yfov = 0.8f;        // radians
    float aspectRatio = 0.0f; // 0: follow the viewport
    float zNear = 0.1f;
    float zFar = 0.0f; // 0: infinite far plane (glTF allows it)
    float xmag = 1.0f; // orthographic half extents
    float ymag = 1.0f;
    int node = -1; // node that places this camera, -1 when no node uses it
};

// KHR_lights_punctual. Placed by `node`; lights point down the node's -Z.
struct Light {
    enum class Type { Directional, Point, Spot };
    std::string name;
    Type type = Type::Point;
    glm::vec3 colour{1.0f};
    float intensity = 1.0f; // lux for directional, candela for point and spot
    float range = 0.0f;     // 0: infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853982f; // pi / 4
    int node = -1;
    // The file's extras {"cliphud": {"castShadows": bool}}; absent: the lighting's default (the
    // sun casts, the others do not).
    std::optional<bool> castShadows;
};

// A tracked object declared in node extras: {"cliphud": {"track": {...}}}. The overlay follows
// the node (animation included).
struct TrackInfo {
    std::string label;
    std::string kind = "vehicle"; // vehicle, waypoint, hazard, ...
    int priority = 0;
    std::optional<glm::vec4> colour;
};

struct Node {
    std::string name;
    int parent = -1;
    int mesh = -1;
    int camera = -1;
    int light = -1;
    int skin = -1; // into Scene::skins: the mesh is skinned (its world matrix is not applied)
    // This frame's morph weights (one per target of the mesh; empty without targets): the
    // node's defaults, else the mesh's, then what animation writes.
    std::vector<float> weights;
    // The local transform is TRS unless the file gave a matrix (then animation cannot move it).
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    bool hasMatrix = false;
    glm::mat4 local{1.0f};
    glm::mat4 world{1.0f};
    std::optional<TrackInfo> track;
    std::string extrasJson; // the node's whole "extras" object as JSON text, or empty
    // EXT_mesh_gpu_instancing: the mesh is drawn once per matrix, at world * matrix (each the
    // instance's T * R * S). Empty: drawn once, at world.
    std::vector<glm::mat4> instances;
    // Per primitive of the mesh: its bounds over every instance, in node space. Filled by
    // Scene::updateInstanceBounds; empty for a node without instances.
    std::vector<Bounds> instanceBounds;
    // World-space boxes of the deformed primitives of a skinned or morphed node's mesh, one per
    // primitive, kept current with the world matrices; empty for a node that does not deform.
    std::vector<Bounds> deformedBounds;
    // MSFT_lod: the node lies in level `lodLevel` of Scene::lodGroups[lodGroup] (the level's
    // own node or below it), drawn only while that level is chosen; -1: in no level.
    int lodGroup = -1;
    int lodLevel = -1;
};

// MSFT_lod: one object at several levels of detail, each level a node (with its children) that
// takes the others' place under the same parent. The renderer draws one level per object, or per
// instance of an instanced one, from how much of the screen it covers (lod_selection.h).
struct LodGroup {
    std::vector<int> levels; // into Scene::nodes, finest first: levels[0] carries the extension
    // MSFT_screencoverage: level k is drawn while the object covers at least coverage[k] of the
    // screen (non-increasing values); with one value per level nothing is drawn below the last.
    // Empty: the file gives no hint, and level 0 is always drawn.
    std::vector<float> coverage;
};

enum class Interpolation { Linear, Step, CubicSpline };
enum class AnimationPath { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
    std::vector<float> times; // strictly increasing, seconds
    // Values per key: vec3 in xyz (translation, scale) or a quaternion as (x, y, z, w).
    // CUBICSPLINE stores three per key: in-tangent, value, out-tangent.
    std::vector<glm::vec4> values;
    // Morph weights instead: `weightCount` floats per value, in `weights` (same layout).
    std::size_t weightCount = 0;
    std::vector<float> weights;
    Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
    int sampler = 0; // into Animation::samplers
    int node = 0;    // into Scene::nodes
    AnimationPath path = AnimationPath::Translation;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    float duration = 0.0f; // last key time over all samplers
};

// One of the file's glTF scenes, as `cliphud info` and the viewer's panel list them.
struct SceneEntry {
    std::string name;
    std::size_t nodes = 0; // nodes it reaches, its roots and all their descendants
};

struct DirectionalLight {
    glm::vec3 direction{-0.35f, -0.55f, -0.75f}; // direction the light travels
    glm::vec3 colour{1.0f, 0.95f, 0.88f};
    float intensity = 3.0f;
};

// How a glTF file stored its geometry, for `cliphud info`; decoding happens at import, so
// nothing after it depends on this.
struct GeometryCompression {
    std::size_t dracoPrimitives = 0; // KHR_draco_mesh_compression
    std::size_t meshoptViews = 0;    // EXT_meshopt_compression buffer views
    bool quantized = false;          // KHR_mesh_quantization listed in extensionsUsed
};

struct Scene {
    std::string name;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<ImageData> images;
    std::vector<SamplerInfo> samplers;
    std::vector<Node> nodes; // parents come before their children
    std::vector<CameraInfo> cameras;
    std::vector<Light> lights;
    std::vector<Animation> animations;
    // The file's scenes (glTF `scenes`; empty for the built-in scene or a file without any),
    // which one `nodes` holds, and which the file names as its default (-1: none given).
    std::vector<SceneEntry> fileScenes;
    int fileScene = -1;
    int defaultFileScene = -1;
    // KHR_materials_variants: the variants' names, and the one the primitives' `material`
    // show now (-1: the file's default materials).
    std::vector<std::string> variants;
    int variant = -1;
    std::vector<Skin> skins;
    std::vector<LodGroup> lodGroups;
    GeometryCompression compression;
    // Used when the scene has no light of its own (a glTF without KHR_lights_punctual).
    DirectionalLight sun;
    glm::vec3 skyZenith{0.25f, 0.45f, 0.85f};
    glm::vec3 skyHorizon{0.75f, 0.82f, 0.9f};
    // The file asks for bloom (scene extras {"cliphud": {"bloom": true}}): bloom.enabled=auto
    // runs it.
    bool bloom = false;

    // Recomputes every node's local matrix from TRS (unless it has a matrix) and world matrix,
    // then the skins' joint matrices and the deformed nodes' bounds.
    void updateWorldTransforms();
    // Fills Node::instanceBounds of every instanced node (after its instances or its mesh's
    // primitive bounds change).
    void updateInstanceBounds();
    // Node-space bounds of primitive `p` of the node's mesh: the primitive's own, or its union
    // over every instance of an instanced node (not deformed).
    Bounds primitiveBounds(const Node& node, std::size_t p) const;
    // World-space box of primitive `p` of node `node`'s mesh as it is drawn this frame: deformed
    // where it is skinned or morphed, over every instance where it is instanced.
    Bounds primitiveWorldBounds(std::size_t node, std::size_t p) const;
    // World-space bounds of every drawn vertex (with the current world matrices), instances
    // and deformation included.
    Bounds bounds() const;
    // Triangles drawn per frame: every instance counts; each object at its finest level of
    // detail (the count render.lod=off draws).
    std::size_t triangleCount() const;
    // Nodes with EXT_mesh_gpu_instancing, and their instances together (finest levels of detail
    // only: a coarser level's instances are the same objects).
    std::size_t instancedNodeCount() const;
    std::size_t instanceCount() const;
    // Longest animation, 0 when the scene has none.
    float animationDuration() const;
    // Sets every primitive's `material` to the one it has in `variant` (KHR_materials_variants),
    // or to its default for -1 or a variant that does not name one for it.
    void selectVariant(int variant);
};

} // namespace cliphud
