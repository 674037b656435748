#include "render/shadows/shadow_layout.h"

#include "render/log.h"
#include "render/shadows/cascades.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace cliphud {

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

    const int perSide = std::max(1, options.atlasSize / std::max(1, options.spotTileSize));
    const int tile = std::min(options.spotTileSize, options.atlasSize);
    const int tiles = perSide * perSide;
    for (const ShadowChoice& c : selection.lights) {
        if (!c.renders() || std::size_t(c.light) >= lights.size()) {
            continue;
        }
        GpuLight& g = lights[std::size_t(c.light)];
        if (c.type == Light::Type::Directional) {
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
        } else if (c.type == Light::Type::Spot) {
            const int index = int(out.spots.size());
            if (index >= tiles) {
                ++out.skippedSpots;
                continue;
            }
            const glm::mat4 viewProj = spotShadowViewProj(g);
            const int x = (index % perSide) * tile;
            const int y = (index / perSide) * tile;
            GpuShadowRecord r;
            r.viewProj = viewProj;
            const float s = float(options.atlasSize);
            r.rect = glm::vec4(float(x) / s, float(y) / s, float(tile) / s, float(tile) / s);
            // The frustum's width at one metre is 2 / proj[0][0]; over the tile's texels.
            const float cosOuter = g.cone.x != 0.0f ? -g.cone.y / g.cone.x : 0.7071f;
            const float halfAngle =
                std::min(std::acos(std::clamp(cosOuter, 0.0f, 1.0f)) * 1.05f + 0.01f, 1.48f);
            r.info = glm::vec4(-1.0f, 1.0f, 2.0f * std::tan(halfAngle) / float(tile), 0.0f);
            g.cone.z = float(out.records.size());
            out.records.push_back(r);
            out.spots.push_back({viewProj, c.light, -1, glm::ivec4(x, y, tile, tile)});
        }
    }
    if (!out.spots.empty()) {
        out.atlasSize = options.atlasSize;
    }
    if (out.skippedSpots > 0) {
        static int warnedAt = -1;
        if (warnedAt != out.skippedSpots) {
            warnedAt = out.skippedSpots;
            logWarning(std::to_string(out.skippedSpots) +
                       " shadow-casting spot light(s) left without shadows: the " +
                       std::to_string(options.atlasSize) + "^2 shadow atlas holds " +
                       std::to_string(tiles) + " tiles of " + std::to_string(tile) +
                       "^2 (raise shadows.atlasSize or lower shadows.spotTileSize)");
        }
    }
    return out;
}

} // namespace cliphud
