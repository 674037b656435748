#pragma once

// Where every tracked object's HUD marker goes this frame: the one pass from TrackedObject to
// something drawable (app/hud draws it with ImGui draw lists; `--markers` writes it out).
//
// Contract:
//  * One PlacedMarker per object, same index, every frame, whatever the input (NaN positions,
//    a 0x0 viewport, duplicate ids): never NaN or Inf in a marker, never a crash. Invalid
//    projections give valid = false, visible = false.
//  * All object positions go through projectAndClipBatch once; then each object's hysteresis
//    (hysteresis.h), kept inside MarkerLayout across frames and keyed by id, so a marker does not
//    flicker at the border nor flip sides behind the camera. State of ids missing from a frame
//    is dropped.
//  * Inside means inside the safe rectangle: the view volume shrunk by the smallest inset. With
//    equal insets (the `overlay.safeMargin` setting) that is exactly the safe rectangle, and a
//    target crossing it moves continuously from its projected point onto the border (the
//    projection places outside points on the ray from the safe centre, which meets the border at
//    the crossing point).
//  * Boxes (a non-zero halfExtent): the marker frames the visible part of the oriented box
//    (box_bounds.h: clipped against the near and side planes, so a box partly behind the camera
//    gets a finite bracket on its own side; hasBounds, boundsMin/Max). Its state stays that of
//    its centre point, but a box whose centre is outside or behind and whose bound reaches into
//    the safe rectangle (a truck in the next lane, half beside the driver) is framed too, not
//    turned into an arrow, and shown even with arrows off. A box wholly out of view (entirely
//    behind the camera, or off screen) gets the edge arrow of its centre, as a point does.
//  * Stale objects (TrackedObject::stale) have their alpha multiplied by staleAlpha, on top of
//    the distance fade and the occlusion dim; stale = true in the marker.
//  * Outside (and behind) markers become arrows on the safe-rectangle border. The angle is the
//    projection's direction, atan2(dy, dx) in screen space (radians, y down: 0 right, pi/2
//    down, +-pi left, -pi/2 up; within 1.2e-5 rad of std::atan2), continuous with the target.
//  * Ranking: higher priority first, then nearer, then id (byte order), then input index (for
//    duplicate ids). Candidates are the valid markers that the options do not hide (arrows off,
//    occlusion mode hide, faded to alpha 0); the best maxMarkers of them are visible.
//  * Stacking: visible arrows are placed in rank order, each at the point of the border nearest
//    its own that keeps at least max(arrowSize, labelHeight when labels are on) along the border
//    from every arrow placed before, so neither arrows nor their labels overlap. The best-ranked
//    arrow sits exactly where it points, and lower ones fan out beside it.
//    The border is walked clockwise from the top-left corner, which is its one seam (arrows on
//    both sides of that corner are not kept apart). An arrow for which the border has no room
//    left is dropped (visible = false, crowded = true). O(n log n) in the number of arrows.

#include "overlay/hysteresis.h"
#include "overlay/overlay_options.h"
#include "overlay/projection.h"
#include "overlay/tracked_object.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace cliphud {

enum class MarkerState : std::uint8_t { Inside, Outside, Behind, Occluded };
enum class BorderEdge : std::uint8_t { None, Left, Top, Right, Bottom };

const char* markerStateName(MarkerState state); // "inside", "outside", "behind", "occluded"
const char* borderEdgeName(BorderEdge edge);    // "none", "left", "top", "right", "bottom"

struct HudCamera {
    glm::mat4 viewProj{1.0f};
    glm::vec3 eye{0.0f}; // world position, for the distances
    Viewport viewport{0.0f, 0.0f, 0.0f, 0.0f};
    DepthConvention depth = DepthConvention::NegativeOneToOne;
    bool infiniteFarPlane = false;
};

// The layout's inputs. The user-facing ones default to the overlay settings' defaults
// (overlay_options.h); the app fills them from OverlayOptions (app/hud/hud_settings.h) and adds
// what only it knows: the label height of its font and the insets of its own panels.
struct MarkerLayoutOptions {
    bool arrows = kOverlayDefaults.arrows; // off: outside and behind markers are hidden
    bool labels = kOverlayDefaults.labels;
    bool stacking = kOverlayDefaults.stacking; // spread arrows apart along the border
    OcclusionMode occlusion = kOverlayDefaults.occlusion;
    float occludedAlpha = kOverlayDefaults.occludedAlpha; // alpha of occluded markers in Dim mode
    float staleAlpha = kOverlayDefaults.staleAlpha;       // alpha factor of stale objects
    Insets safeArea{};                                    // px inward from each viewport edge
    int maxMarkers = kOverlayDefaults.maxMarkers;         // visible markers at most (<= 0: none)
    float fadeStart = kOverlayDefaults.fadeStart;         // m: full alpha up to here
    float fadeEnd = kOverlayDefaults.fadeEnd;             // m: fadeMinAlpha from here on
    float fadeMinAlpha = kOverlayDefaults.fadeMinAlpha;   // 0 hides markers beyond fadeEnd
    float arrowSize = kOverlayDefaults.arrowSize; // px: arrow length, least spacing of arrows
    float labelHeight = 0.0f; // px: label box height, the spacing stacked labels need
    float markerSize = kOverlayDefaults.markerSize; // px: radius of a point marker, places labels
    float labelGap = 4.0f;                          // px between a marker or arrow and its label
    HysteresisOptions hysteresis{};
};

struct PlacedMarker {
    MarkerState state = MarkerState::Outside;
    BorderEdge edge = BorderEdge::None; // where the arrow sits; None when inside
    bool valid = false;                 // the projection had a usable input
    bool visible = false;               // drawn this frame
    bool crowded = false;               // a ranked arrow dropped for want of border room
    bool occluded = false;              // the caller's depth test said so (inside markers only)
    // boundsMin/Max frame the box's visible part, drawn as a bracket when visible. Set for the
    // ranked boxes whose centre is inside, and for every box whose centre is out of view but
    // which shows in the safe rectangle (that decides whether it is an arrow).
    bool hasBounds = false;
    bool stale = false; // the object is stale (TrackedObject::stale): alpha x staleAlpha
    bool showLabel = false;
    std::uint32_t rank = kUnranked; // position in the ranking among candidates, 0 = best
    glm::vec2 screen{0.0f};         // inside: projected point; outside: projection's border point
    glm::vec2 boundsMin{0.0f}, boundsMax{0.0f}; // px, clamped to the viewport
    glm::vec2 arrow{0.0f};                      // arrow tip on the border, after stacking
    glm::vec2 direction{0.0f, 1.0f};            // unit, from the safe centre toward the target
    float angle = 0.0f;               // atan2(direction.y, direction.x) for arrows; 0 when inside
    float distance = 0.0f;            // m from the eye (0 when not finite)
    float depth = 0.0f;               // viewport depth of the point, when inside
    float alpha = 0.0f;               // fade x occlusion dim x stale dim, in [0, 1]
    glm::vec2 label{0.0f};            // label anchor
    glm::vec2 labelAlign{0.5f, 0.0f}; // the anchor is at labelAlign * text size within the text
    static constexpr std::uint32_t kUnranked = 0xffffffffu;
};

class MarkerLayout {
public:
    // Places this frame's markers. occluded: empty, or one flag per object (nonzero: behind
    // scene geometry), from the caller's depth test of last frame's result or of its own.
    const std::vector<PlacedMarker>& update(const std::vector<TrackedObject>& objects,
                                            const HudCamera& camera,
                                            const MarkerLayoutOptions& options,
                                            const std::vector<std::uint8_t>& occluded = {});

    const std::vector<PlacedMarker>& markers() const { return mMarkers; }
    // Visible marker indices, best rank first (draw them in reverse so the best is on top).
    const std::vector<std::uint32_t>& visibleOrder() const { return mVisible; }

    void reset(); // forget all hysteresis

private:
    void gather(const std::vector<TrackedObject>& objects, const glm::vec3& eye);
    void rank(const std::vector<TrackedObject>& objects, const MarkerLayoutOptions& options);
    void stack(const SafeRect& safe, const MarkerLayoutOptions& options);

    std::vector<PlacedMarker> mMarkers;
    std::vector<std::uint32_t> mVisible;
    // Hysteresis per object, index-aligned with mIds (last frame's ids).
    std::vector<MarkerHysteresis> mStates, mNextStates;
    std::vector<std::string> mIds;
    std::unordered_map<std::string, std::uint32_t> mIdIndex; // built only when ids moved
    // Scratch, kept to avoid allocating per frame.
    std::vector<glm::vec3> mPositions;
    std::vector<float> mDistances;
    std::vector<int> mPriorities;
    static constexpr std::uint8_t kStale = 1u, kBoxed = 2u;
    std::vector<std::uint8_t> mTraits; // kStale, kBoxed (a non-zero halfExtent)
    std::vector<float> mRadii;         // |halfExtent| of boxes: the sphere around the box
    std::vector<std::uint32_t> mMoved;
    std::vector<float> mScreenX, mScreenY, mDirX, mDirY, mDepth;
    std::vector<std::uint8_t> mFlags;
    struct RankKey {
        std::uint64_t key; // priority then distance, ascending = better
        std::uint32_t index;
    };
    static void radixSort(std::vector<RankKey>& keys, std::vector<RankKey>& scratch);
    std::vector<RankKey> mKeys, mKeysScratch;
    std::vector<std::uint64_t> mKeyOnly;
    std::vector<std::uint32_t> mArrows;
};

} // namespace cliphud
