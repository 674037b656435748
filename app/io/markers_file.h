#pragma once
// `cliphud render ... --markers FILE.jsonl`: every tracked object's HUD state, one JSON line per
// frame, for tests and for users who check their overlay against their simulator:
//   {"frame": 0, "t": 0.0, "objects": [{"id": "car12", "label": "Car 12", "kind": "vehicle",
//     "state": "inside", "wasInside": true, "behind": false, "occluded": false,
//     "visible": true, "screen": [x, y], "arrow": [x, y], "edge": "none", "angle": 0.0,
//     "distance": 48.2, "stale": false, "bounds": [x0, y0, x1, y1]}, ...]}
// screen: the marker's point (inside) or the projection's border point (outside); arrow: where
// the arrow is drawn after stacking; angle: radians, atan2 of the direction in screen space
// (y down). wasInside is the projection's flag (true also for an occluded on-screen object).
// stale: always written, true for an object not updated for tracking.staleAfter (drawn dimmed
// by overlay.staleAlpha). bounds: only for a marker drawn as a bracket, the rectangle it frames
// (px, top-left and bottom-right; the visible part of the box, also when its centre is out of
// view); absent for rings and arrows.
// The file is written to FILE.partial and renamed by finish(), so an interrupted run never
// leaves a file that looks complete. Errors throw OutputError naming the file.

#include "overlay/marker_layout.h"
#include "overlay/tracked_object.h"

#include <fstream>
#include <string>
#include <vector>

namespace cliphud {

class MarkersFile {
public:
    explicit MarkersFile(std::string path);
    ~MarkersFile(); // without finish(): removes the partial file

    void write(int frame, double seconds, const std::vector<TrackedObject>& objects,
               const std::vector<PlacedMarker>& markers);
    void finish();

private:
    std::string mPath;
    std::string mPartial;
    std::ofstream mOut;
    bool mFinished = false;
};

// One frame's line (without the newline).
std::string markersLine(int frame, double seconds, const std::vector<TrackedObject>& objects,
                        const std::vector<PlacedMarker>& markers);

} // namespace cliphud
