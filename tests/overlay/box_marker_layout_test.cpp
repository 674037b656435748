// MarkerLayout with oriented boxes and stale objects: the bracket frames the turned box's visible
// part (box_bounds.h), a box whose centre is beside or behind the camera but which shows is
// framed rather than given an arrow, one wholly out of view gets its centre's arrow, and stale
// objects are dimmed by staleAlpha.

#include "overlay/box_bounds.h"
#include "overlay/marker_layout.h"
#include "tests/support/hud_camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

constexpr Viewport kView{0.0f, 0.0f, 1280.0f, 720.0f};
const glm::vec3 kEye(0.0f, 1.2f, 0.0f);
const glm::vec3 kTruckHalf(0.95f, 0.8f, 2.25f); // 1.9 m wide, 1.6 m high, 4.5 m long (z)

HudCamera camera() {
    return forwardCamera(kEye, kView);
}

TrackedObject truck(const std::string& id, glm::vec3 position, float headingDegrees = 0.0f) {
    TrackedObject o;
    o.id = id;
    o.label = id;
    o.position = position;
    o.halfExtent = kTruckHalf;
    o.orientation = glm::angleAxis(glm::radians(headingDegrees), glm::vec3(0, 1, 0));
    return o;
}

TEST(BoxMarkerLayout, BracketFramesTheOrientedBox) {
    const HudCamera cam = camera();
    const TrackedObject o = truck("t", glm::vec3(0.5f, 1.0f, -15.0f), 30.0f);
    MarkerLayout layout;
    const PlacedMarker m = layout.update({o}, cam, {})[0];
    ASSERT_TRUE(m.hasBounds);
    EXPECT_EQ(m.state, MarkerState::Inside);
    BoxBounds b;
    ASSERT_TRUE(orientedBoxBounds(o.position, o.orientation, o.halfExtent, cam.viewProj,
                                  cam.viewport, cam.depth, b));
    EXPECT_EQ(m.boundsMin, b.min);
    EXPECT_EQ(m.boundsMax, b.max);
    // Turned, it is not the bracket of the unturned box.
    MarkerLayout straight;
    const PlacedMarker s = straight.update({truck("t", glm::vec3(0.5f, 1.0f, -15.0f))}, cam, {})[0];
    EXPECT_GT(m.boundsMax.x - m.boundsMin.x, s.boundsMax.x - s.boundsMin.x + 20.0f);
    EXPECT_GE(m.label.y, m.boundsMax.y);
}

TEST(BoxMarkerLayout, TruckBesideTheCameraIsFramedAtItsEdgeNotAnArrow) {
    const HudCamera cam = camera();
    for (float heading : {0.0f, 30.0f}) {
        SCOPED_TRACE(heading);
        // Centre 0.5 m ahead of the eye plane and 2.5 m to the right: far outside the view,
        // while the truck's front fills the right edge.
        const TrackedObject o = truck("truck", glm::vec3(2.5f, 0.8f, -0.5f), heading);
        for (bool arrows : {true, false}) {
            MarkerLayoutOptions options;
            options.arrows = arrows; // framed even with arrows off: it is on screen
            MarkerLayout layout;
            const PlacedMarker m = layout.update({o}, cam, options)[0];
            EXPECT_TRUE(m.valid);
            EXPECT_NE(m.state, MarkerState::Inside);
            EXPECT_TRUE(m.visible);
            ASSERT_TRUE(m.hasBounds);
            EXPECT_FLOAT_EQ(m.boundsMax.x, kView.width);
            EXPECT_GT(m.boundsMin.x, 0.5f * kView.width);
            EXPECT_EQ(m.edge, BorderEdge::None); // not placed on the border as an arrow
            EXPECT_TRUE(std::isfinite(m.label.x) && std::isfinite(m.label.y));
            EXPECT_GE(m.label.y, m.boundsMax.y);
        }
    }
}

TEST(BoxMarkerLayout, BoxWhollyBehindGetsItsCentresArrow) {
    const HudCamera cam = camera();
    // A truck close behind on the left, and its point-marker twin at the same place.
    const TrackedObject box = truck("box", glm::vec3(-3.0f, 0.8f, 4.0f));
    TrackedObject point = box;
    point.id = "point";
    point.halfExtent = glm::vec3(0.0f);
    MarkerLayoutOptions options;
    options.stacking = false; // both arrows exactly where they point
    MarkerLayout layout;
    const auto& markers = layout.update({box, point}, cam, options);
    EXPECT_EQ(markers[0].state, MarkerState::Behind);
    EXPECT_FALSE(markers[0].hasBounds);
    EXPECT_TRUE(markers[0].visible);
    EXPECT_EQ(markers[0].edge, BorderEdge::Left);
    EXPECT_EQ(markers[0].arrow, markers[1].arrow);
    EXPECT_EQ(markers[0].angle, markers[1].angle);
    // With arrows off it is hidden, as a point is.
    options.arrows = false;
    MarkerLayout off;
    EXPECT_FALSE(off.update({box}, cam, options)[0].visible);
}

TEST(BoxMarkerLayout, BoxShowingOnlyInTheSafeMarginIsAnArrow) {
    // The truck nearly past: its visible sliver lies within the 24 px margin at the right edge,
    // outside the safe rectangle, so it is an arrow on the border like any outside marker.
    const HudCamera cam = camera();
    const TrackedObject o = truck("t", glm::vec3(2.5f, 0.8f, 0.69f)); // front 1.56 m ahead
    BoxBounds b;
    ASSERT_TRUE(orientedBoxBounds(o.position, o.orientation, o.halfExtent, cam.viewProj,
                                  cam.viewport, cam.depth, b));
    ASSERT_GT(b.min.x, kView.width - 24.0f);
    MarkerLayoutOptions options;
    options.safeArea = {24.0f, 24.0f, 24.0f, 24.0f};
    MarkerLayout layout;
    const PlacedMarker m = layout.update({o}, cam, options)[0];
    EXPECT_FALSE(m.hasBounds);
    EXPECT_TRUE(m.visible);
    EXPECT_EQ(m.edge, BorderEdge::Right);
    // Without the margin it is framed.
    MarkerLayout noMargin;
    EXPECT_TRUE(noMargin.update({o}, cam, {})[0].hasBounds);
}

TEST(BoxMarkerLayout, StaleObjectIsDimmedByStaleAlpha) {
    const HudCamera cam = camera();
    TrackedObject fresh = truck("fresh", glm::vec3(-2.0f, 1.0f, -20.0f));
    TrackedObject stale = truck("stale", glm::vec3(2.0f, 1.0f, -20.0f));
    stale.stale = true;
    TrackedObject staleArrow = stale; // behind: an arrow, dimmed alike
    staleArrow.id = "stale arrow";
    staleArrow.position = glm::vec3(-5.0f, 1.0f, 10.0f);
    TrackedObject freshArrow = staleArrow;
    freshArrow.id = "fresh arrow";
    freshArrow.stale = false;
    freshArrow.position = glm::vec3(5.0f, 1.0f, 10.0f);
    MarkerLayoutOptions options;
    options.staleAlpha = 0.4f;
    MarkerLayout layout;
    const auto& m = layout.update({fresh, stale, staleArrow, freshArrow}, cam, options);
    EXPECT_FALSE(m[0].stale);
    EXPECT_TRUE(m[1].stale);
    EXPECT_TRUE(m[2].stale);
    EXPECT_FALSE(m[3].stale);
    EXPECT_FLOAT_EQ(m[0].alpha, 1.0f);
    EXPECT_FLOAT_EQ(m[1].alpha, 0.4f);
    EXPECT_FLOAT_EQ(m[2].alpha, 0.4f);
    EXPECT_FLOAT_EQ(m[3].alpha, 1.0f);
    EXPECT_TRUE(m[1].visible && m[1].hasBounds);

    // On top of the occlusion dim and the distance fade.
    options.occlusion = OcclusionMode::Dim;
    options.occludedAlpha = 0.5f;
    options.fadeStart = 0.0f;
    options.fadeEnd = 40.0f;
    options.fadeMinAlpha = 0.2f;
    MarkerLayout dimmed;
    const auto& d = dimmed.update({fresh, stale}, cam, options, {1, 1});
    const float fade = 1.0f + (0.2f - 1.0f) * (d[0].distance / 40.0f);
    EXPECT_NEAR(d[0].alpha, fade * 0.5f, 1e-6f);
    EXPECT_NEAR(d[1].alpha, fade * 0.5f * 0.4f, 1e-6f);

    // staleAlpha 0 hides stale markers (not even ranked), 1 does not dim.
    options = {};
    options.staleAlpha = 0.0f;
    MarkerLayout hidden;
    const auto& h = hidden.update({fresh, stale}, cam, options);
    EXPECT_TRUE(h[0].visible);
    EXPECT_FALSE(h[1].visible);
    EXPECT_EQ(h[1].rank, PlacedMarker::kUnranked);
    options.staleAlpha = 1.0f;
    MarkerLayout full;
    EXPECT_FLOAT_EQ(full.update({stale}, cam, options)[0].alpha, 1.0f);
    // The default is the setting's default.
    EXPECT_FLOAT_EQ(MarkerLayoutOptions{}.staleAlpha, kOverlayDefaults.staleAlpha);
}

TEST(BoxMarkerLayout, NonFiniteBoxesGiveNoBracketAndNoNaN) {
    const HudCamera cam = camera();
    const float nan = std::nanf("");
    std::vector<TrackedObject> objects;
    objects.push_back(truck("nan extent", glm::vec3(0, 1, -20)));
    objects.back().halfExtent.y = nan;
    objects.push_back(truck("nan orientation", glm::vec3(1, 1, -20)));
    objects.back().orientation.x = nan;
    objects.push_back(truck("zero orientation", glm::vec3(-1, 1, -20)));
    objects.back().orientation = glm::quat(0, 0, 0, 0);
    objects.push_back(truck("inf extent beside", glm::vec3(2.5f, 0.8f, -0.5f)));
    objects.back().halfExtent.z = INFINITY;
    MarkerLayout layout;
    const auto& markers = layout.update(objects, cam, {});
    for (const PlacedMarker& m : markers) {
        EXPECT_FALSE(m.hasBounds);
        EXPECT_TRUE(std::isfinite(m.boundsMin.x + m.boundsMin.y + m.boundsMax.x + m.boundsMax.y));
        EXPECT_TRUE(std::isfinite(m.label.x + m.label.y + m.alpha));
    }
    // The ones in view still get their ring.
    EXPECT_TRUE(markers[0].visible && markers[0].state == MarkerState::Inside);
}

} // namespace
} // namespace cliphud::test
