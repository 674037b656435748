#include "app/hud/hud_frame.h"

#include "overlay/projection_batch.h"

#include <glm/glm.hpp>

namespace cliphud {

HudCamera hudCamera(const Camera& camera, int width, int height) {
    HudCamera c;
    const float aspect = height > 0 ? float(width) / float(height) : 1.0f;
    c.viewProj = camera.projection(aspect) * camera.view();
    c.eye = camera.eye;
    c.viewport = {0.0f, 0.0f, float(width), float(height)};
    c.depth = DepthConvention::NegativeOneToOne;
    c.infiniteFarPlane = camera.zFar == 0.0f;
    return c;
}

const std::vector<OcclusionProbe>& HudFrame::begin(const std::vector<TrackedObject>& objects,
                                                   const HudCamera& camera) {
    mObjects = &objects;
    mCamera = camera;
    const std::size_t n = objects.size();
    mPositions.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        mPositions[i] = objects[i].position;
    }
    mX.resize(n);
    mY.resize(n);
    mDirX.resize(n);
    mDirY.resize(n);
    mDepth.resize(n);
    mFlags.resize(n);
    ClipOptions options;
    options.depth = camera.depth;
    options.infiniteFarPlane = camera.infiniteFarPlane;
    projectAndClipBatch(
        mPositions.data(), n, camera.viewProj, camera.viewport, options,
        {mX.data(), mY.data(), mDirX.data(), mDirY.data(), mDepth.data(), mFlags.data()});
    mProbes.clear();
    mProbeObject.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if ((mFlags[i] & kClipValid) && (mFlags[i] & kClipWasInside)) {
            mProbes.push_back(
                {{mX[i], mY[i]}, mDepth[i], glm::length(objects[i].halfExtent) + 0.5f});
            mProbeObject.push_back(std::uint32_t(i));
        }
    }
    return mProbes;
}

const std::vector<PlacedMarker>& HudFrame::place(const MarkerLayoutOptions& options,
                                                 const std::vector<std::uint8_t>& results) {
    static const std::vector<TrackedObject> kNone;
    const std::vector<TrackedObject>& objects = mObjects ? *mObjects : kNone;
    mOccluded.assign(objects.size(), 0);
    if (results.size() == mProbes.size()) {
        for (std::size_t p = 0; p < results.size(); ++p) {
            mOccluded[mProbeObject[p]] = results[p];
        }
    }
    return mLayout.update(objects, mCamera, options, mOccluded);
}

HudDrawCounts HudFrame::draw(ImDrawList& list, const HudStyle& style) const {
    static const std::vector<TrackedObject> kNone;
    return drawHud(list, mObjects ? *mObjects : kNone, mLayout, style);
}

} // namespace cliphud
