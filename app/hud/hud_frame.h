#pragma once
// One frame of the HUD in the order the renderer needs it, shared by the viewer and
// `cliphud render`:
//   1. begin(objects, camera): projects every object and lists an occlusion probe for each one
//      inside the view (the renderer's overlay-occlusion pass answers them from this frame's
//      depth buffer);
//   2. place(results): runs the marker layout with those answers (one flag per object);
//   3. draw(list): builds the ImGui draw list.
// So the markers drawn in a frame use that frame's depth test, with no frame of lag.
//
// Contract: ImGui core only, like hud_draw.h. The probe tolerance is the object's half-diagonal
// plus 0.5 m, so an object's own surface never hides its centre. Objects and camera passed to
// begin() must stay alive until place() returns.

#include "app/hud/hud_draw.h"
#include "overlay/marker_layout.h"
#include "render/camera.h"
#include "overlay/occlusion_probe.h"

#include <cstdint>
#include <vector>

namespace cliphud {

// The HUD's view of a render camera on an output of width x height pixels.
HudCamera hudCamera(const Camera& camera, int width, int height);

class HudFrame {
public:
    const std::vector<OcclusionProbe>& begin(const std::vector<TrackedObject>& objects,
                                             const HudCamera& camera);
    // results: one byte per probe from the occlusion pass; empty when it did not run.
    const std::vector<PlacedMarker>& place(const MarkerLayoutOptions& options,
                                           const std::vector<std::uint8_t>& results);
    HudDrawCounts draw(ImDrawList& list, const HudStyle& style) const;

    const MarkerLayout& layout() const { return mLayout; }
    const std::vector<std::uint8_t>& occluded() const { return mOccluded; } // per object

private:
    MarkerLayout mLayout;
    const std::vector<TrackedObject>* mObjects = nullptr;
    HudCamera mCamera;
    std::vector<OcclusionProbe> mProbes;
    std::vector<std::uint32_t> mProbeObject; // object index of each probe
    std::vector<std::uint8_t> mOccluded;
    std::vector<glm::vec3> mPositions;
    std::vector<float> mX, mY, mDirX, mDirY, mDepth;
    std::vector<std::uint8_t> mFlags;
};

} // namespace cliphud
