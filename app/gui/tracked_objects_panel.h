#pragma once
// The viewer's list of tracked objects in the Overlay section: each one's label, kind, distance
// and HUD state this frame (inside, outside, behind, occluded; crowded or hidden when the layout
// dropped it), so a user can see why a marker is or is not on screen.

#include "overlay/marker_layout.h"
#include "overlay/tracked_object.h"

#include <vector>

namespace cliphud {

// markers may be shorter than objects (before the first frame): those rows show no state.
void drawTrackedObjectsList(const std::vector<TrackedObject>& objects,
                            const std::vector<PlacedMarker>& markers);

} // namespace cliphud
