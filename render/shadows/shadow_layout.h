#pragma once
// Where this frame's shadows go (no GL): one view per cascade of each casting directional light
// (a layer each of the cascade array texture) and one per casting spot light (a tile each of the
// atlas), and the records the forward shader reads (shaders/shadows.glsl): GPU light i's
// cone.z becomes the index of its first record. When more casting spot lights reach the view
// than the atlas has tiles, the nearest to the eye get them and the rest cast none this frame,
// with a warning once a run.

#include "render/camera.h"
#include "render/lighting/light_list.h"
#include "render/options.h"
#include "render/shadows/shadow_casters.h"

#include <glm/glm.hpp>

#include <vector>

namespace cliphud {

// std430 layout of ShadowRecord in shaders/shadows.glsl.
struct GpuShadowRecord {
    glm::mat4 viewProj; // world to the map's clip space
    glm::vec4 rect;     // the atlas tile: uv offset xy, uv scale zw (cascades: 0, 0, 1, 1)
    // x: array layer of the cascade, -1 for an atlas tile; y: cascades of this light (on its
    // first record); z: metres per texel (a spot light's: per metre of distance); w: unused
    glm::vec4 info;
};
static_assert(sizeof(GpuShadowRecord) == 96, "GpuShadowRecord must match ShadowRecord");

// std430 layout of the header in front of the records (shaders/shadows.glsl).
struct GpuShadowHeader {
    glm::vec4 splits{0.0f};  // view depth where cascade i ends
    glm::vec4 eye{0.0f};     // xyz; w: PCF filter width in texels
    glm::vec4 forward{0.0f}; // the view's forward direction; w: the normal offset in texels
};
static_assert(sizeof(GpuShadowHeader) == 48, "GpuShadowHeader must match the shader's");

struct ShadowView {
    glm::mat4 viewProj;
    int light = 0;          // GPU light index
    int layer = -1;         // cascade array layer, -1: an atlas tile
    glm::ivec4 viewport{0}; // x, y, width, height in texels of its layer or of the atlas
};

struct ShadowLayout {
    GpuShadowHeader header;
    std::vector<GpuShadowRecord> records;
    std::vector<ShadowView> cascades; // layer order
    std::vector<ShadowView> spots;    // tile order
    int layers = 0;                   // cascade array layers (0: no cascade texture)
    int mapSize = 0;
    glm::ivec2 atlasSize{0}; // the atlas's texels, as many tiles as are placed (0: no atlas)
    int skippedSpots = 0;    // casting spot lights in view left without a tile
};

// The spot-light atlas for `lights` casting spot lights in view: tiles of `tile` texels, at
// most `perSide` a side (shadows.atlasSize / shadows.spotTileSize), `placed` of the lights
// given one, in an atlas of `size` texels: a power of two of columns, then the rows they fill.
struct SpotAtlas {
    int tile = 0;
    int perSide = 0;
    int placed = 0;
    glm::ivec2 size{0}; // 0: no atlas
    int columns() const { return size.x / tile; }
};
SpotAtlas spotAtlas(const ShadowOptions& options, int lights);

// Lays out the selection's rendering lights and writes their record indices into `lights`.
ShadowLayout layoutShadows(const ShadowSelection& selection, std::vector<GpuLight>& lights,
                           const Camera& camera, float aspect, const ShadowOptions& options,
                           const Bounds& casters);

} // namespace cliphud
