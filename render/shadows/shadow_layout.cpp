#include "render/shadows/shadow_layout.h"

#include "render/log.h"
#include "render/shadows/cascades.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace cliphud {
namespace {

int powerOfTwoAtLeast(int n) {
    int p = 1;
    while (p < n) {
        p *= 2;
    }
    return p;
}

} // namespace

SpotAtlas spotAtlas(const ShadowOptions& options, int lights) {
    SpotAtlas a;
    a.tile = std::max(1, std::min(options.spotTileSize, options.atlasSize));
    a.perSide = std::max(1, options.atlasSize / a.tile);
    a.placed = std::clamp(lights, 0, a.perSide * a.perSide);
    if (a.placed > 0) {
        const int columns = std::min(a.perSide, powerOfTwoAtLeast(a.placed));
        a.size = glm::ivec2(columns, (a.placed + columns - 1) / columns) * a.tile;
    }
    return a;
}

ShadowLayout layoutShadows(const ShadowSelection& selection, std::vector<GpuLight>& lights,
                           const Camera& camera, float aspect, const ShadowOptions& options,
                           const Bounds& casters) {
    ShadowLayout out;
    const int cascades = std::clamp(options.cascades, 1, 4);
    const float zNear = camera.orthographic ? 0.0f : camera.zNear;
    float zFar = options.distance;
    if (camera.zFar > 0.0f) {
        zFar = std::min(zFar, camera.zFar);
    }
    const std::vector<float> splits =
        cascadeSplits(std::max(zNear, 1e-3f), zFar, cascades, options.splitLambda);
    for (int i = 0; i < 4; ++i) {
        out.header.splits[i] = i < cascades ? splits[std::size_t(i) + 1] : 0.0f;
    }
    out.header.eye = glm::vec4(camera.eye, options.filter);
    out.header.forward = glm::vec4(-camera.backward(), options.normalOffset);
    out.mapSize = options.mapSize;

    std::vector<std::pair<float, int>> spots; // distance from the eye, GPU light index
    for (const ShadowChoice& c : selection.lights) {
        if (!c.renders() || std::size_t(c.light) >= lights.size()) {
            continue;
        }
        GpuLight& g = lights[std::size_t(c.light)];
        if (c.type == Light::Type::Spot) {
            spots.emplace_back(glm::distance(glm::vec3(g.position), camera.eye), c.light);
        } else if (c.type == Light::Type::Directional) {
            g.cone.z = float(out.records.size());
            for (int i = 0; i < cascades; ++i) {
                const CascadeFit fit =
                    fitCascade(camera, aspect, splits[std::size_t(i)], splits[std::size_t(i) + 1],
                               glm::vec3(g.direction), options.mapSize, casters, options.snap);
                GpuShadowRecord r;
                r.viewProj = fit.viewProj;
                r.rect = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
                r.info = glm::vec4(float(out.layers), i == 0 ? float(cascades) : 0.0f,
                                   fit.texelWorld, 0.0f);
                out.records.push_back(r);
                out.cascades.push_back({fit.viewProj, c.light, out.layers,
                                        glm::ivec4(0, 0, options.mapSize, options.mapSize)});
                ++out.layers;
            }
        }
    }
    if (spots.empty()) {
        return out;
    }
    // The nearest lights take the tiles: a far lamp's shadow covers fewer pixels than a near
    // one's, so that is the loss a full atlas should take.
    std::stable_sort(spots.begin(), spots.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    const SpotAtlas geometry = spotAtlas(options, int(spots.size()));
    const int placed = geometry.placed;
    const int tile = geometry.tile;
    const int columns = geometry.columns();
    out.skippedSpots = int(spots.size()) - placed;
    out.atlasSize = geometry.size;
    const glm::vec2 atlas(out.atlasSize);
    for (int index = 0; index < placed; ++index) {
        GpuLight& g = lights[std::size_t(spots[std::size_t(index)].second)];
        const glm::mat4 viewProj = spotShadowViewProj(g);
        const int x = (index % columns) * tile;
        const int y = (index / columns) * tile;
        GpuShadowRecord r;
        r.viewProj = viewProj;
        r.rect = glm::vec4(float(x) / atlas.x, float(y) / atlas.y, float(tile) / atlas.x,
                           float(tile) / atlas.y);
        // The frustum's width at one metre is 2 / proj[0][0]; over the tile's texels.
        const float cosOuter = g.cone.x != 0.0f ? -g.cone.y / g.cone.x : 0.7071f;
        const float halfAngle =
            std::min(std::acos(std::clamp(cosOuter, 0.0f, 1.0f)) * 1.05f + 0.01f, 1.48f);
        r.info = glm::vec4(-1.0f, 1.0f, 2.0f * std::tan(halfAngle) / float(tile), 0.0f);
        g.cone.z = float(out.records.size());
        out.records.push_back(r);
        out.spots.push_back(
            {viewProj, spots[std::size_t(index)].second, -1, glm::ivec4(x, y, tile, tile)});
    }
    if (out.skippedSpots > 0) {
        // Once a run: a drive past many lamps would otherwise repeat it as the count changes.
        static bool warned = false;
        if (!warned) {
            warned = true;
            logWarning(std::to_string(spots.size()) +
                       " shadow-casting spot lights reach the view, but the " +
                       std::to_string(options.atlasSize) + "^2 shadow atlas holds " +
                       std::to_string(placed) + " tiles of " + std::to_string(tile) +
                       "^2: the nearest " + std::to_string(placed) +
                       " cast shadows (raise shadows.atlasSize or lower shadows.spotTileSize)");
        }
    }
    return out;
}

} // namespace cliphud
