#pragma once
// Which level of detail of each MSFT_lod object (Scene::lodGroups) a frame draws: chosen once per
// frame from the camera, then obeyed by every view, the mirrored one and the shadow maps too, so
// a reflection or a shadow shows the level of the object it belongs to.
//
// An object's screen coverage is the area of its bounding sphere projected at its centre's
// distance over the image's area, pi r^2 P00 P11 / (4 d^2), as MSFT_screencoverage means it
// (the area ratio Babylon.js, the extension's first loader, uses); 1 from inside the sphere.
// The finest level whose threshold it reaches is drawn; below the last of one value per level
// nothing is. An instanced object chooses per instance, from the finest level's instance
// matrices (the levels' instances correspond by index).
//
// Contract: choose() before the views ask; answers hold until the next choose().

#include "render/scene/gpu_scene.h"
#include "render/scene/scene.h"

#include <glm/glm.hpp>

#include <vector>

namespace cliphud {

struct LodCounts {
    long objects = 0; // objects (instances of instanced ones) with levels
    long coarser = 0; // of them, drawn at a level other than their finest
    long hidden = 0;  // of them, below their last threshold: not drawn
};

class LodSelection {
public:
    // `enabled` false: every object at its finest level. `scale` multiplies each coverage.
    void choose(const Scene& scene, const GpuScene& gpu, const glm::mat4& view,
                const glm::mat4& projection, bool enabled, float scale);

    // Whether node `node`'s own draws are drawn: true outside every object's levels.
    bool drawn(const Scene& scene, int node) const;
    // For an instanced draw of `node`: whether its instance `index` (counted from the draw's
    // firstInstance, as GpuScene orders them) is drawn.
    bool instanceDrawn(const Scene& scene, int node, int index) const;

    LodCounts counts() const { return mCounts; }

    // The level for a coverage (exposed for the tests): the finest whose threshold it reaches,
    // -1 below the last of one threshold per level.
    static int levelFor(const LodGroup& group, float coverage);
    static float coverage(const glm::vec3& viewCentre, float radius, const glm::mat4& projection);

private:
    std::vector<int> mLevel; // per group, for its non-instanced draws
    // Per group, per instance of its finest level (empty for a group without instances).
    std::vector<std::vector<int>> mInstanceLevel;
    LodCounts mCounts;
};

} // namespace cliphud
