// MarkerLayout: where each tracked object's marker, arrow and label go, frame after frame.

#include "overlay/marker_layout.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

constexpr float kPi = 3.14159265358979f;
const glm::vec3 kEye(0.0f, 1.5f, 0.0f);

// Eye at kEye, yawed by `yawDegrees` (positive turns left) from looking down -z; 60 degree
// vertical field of view.
HudCamera camera(float yawDegrees = 0.0f, Viewport viewport = {0, 0, 1280, 720}) {
    const float yaw = glm::radians(yawDegrees);
    const glm::vec3 forward(-std::sin(yaw), 0.0f, -std::cos(yaw));
    const glm::mat4 view = glm::lookAt(kEye, kEye + forward, glm::vec3(0, 1, 0));
    const float aspect = viewport.height > 0.0f ? viewport.width / viewport.height : 1.0f;
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), aspect, 0.1f, 1000.0f);
    HudCamera c;
    c.viewProj = proj * view;
    c.eye = kEye;
    c.viewport = viewport;
    return c;
}

TrackedObject object(const std::string& id, glm::vec3 position, int priority = 0) {
    TrackedObject o;
    o.id = id;
    o.label = id;
    o.position = position;
    o.priority = priority;
    return o;
}

glm::vec2 shownAt(const PlacedMarker& m) {
    const bool inside = m.state == MarkerState::Inside || m.state == MarkerState::Occluded;
    return inside ? m.screen : m.arrow;
}

float wrappedDifference(float a, float b) {
    float d = std::fabs(a - b);
    return std::min(d, 2.0f * kPi - d);
}

bool allFinite(const PlacedMarker& m) {
    const float values[] = {
        m.screen.x, m.screen.y, m.boundsMin.x, m.boundsMin.y, m.boundsMax.x,  m.boundsMax.y,
        m.arrow.x,  m.arrow.y,  m.direction.x, m.direction.y, m.angle,        m.distance,
        m.depth,    m.alpha,    m.label.x,     m.label.y,     m.labelAlign.x, m.labelAlign.y};
    return std::all_of(std::begin(values), std::end(values),
                       [](float v) { return std::isfinite(v); });
}

TEST(MarkerLayout, InsideMarkerSitsAtTheProjectedPoint) {
    const HudCamera cam = camera();
    const glm::vec3 p(2.0f, 2.5f, -20.0f);
    MarkerLayout layout;
    const auto& markers = layout.update({object("a", p)}, cam, {});
    ASSERT_EQ(markers.size(), 1u);
    const PlacedMarker& m = markers[0];
    const glm::vec4 c = cam.viewProj * glm::vec4(p, 1.0f);
    const glm::vec2 expected((c.x / c.w + 1.0f) * 640.0f, (1.0f - c.y / c.w) * 360.0f);
    EXPECT_EQ(m.state, MarkerState::Inside);
    EXPECT_TRUE(m.visible);
    EXPECT_NEAR(m.screen.x, expected.x, 1e-3f);
    EXPECT_NEAR(m.screen.y, expected.y, 1e-3f);
    EXPECT_NEAR(m.distance, glm::length(p - kEye), 1e-4f);
    EXPECT_EQ(m.edge, BorderEdge::None);
    // The label hangs centred below the ring.
    EXPECT_NEAR(m.label.x, m.screen.x, 1e-4f);
    EXPECT_GT(m.label.y, m.screen.y);
    EXPECT_EQ(m.labelAlign, glm::vec2(0.5f, 0.0f));
}

TEST(MarkerLayout, BoundsFrameTheProjectedBox) {
    const HudCamera cam = camera();
    TrackedObject o = object("car", glm::vec3(0.0f, 1.5f, -20.0f));
    o.halfExtent = glm::vec3(1.0f, 0.75f, 2.0f);
    MarkerLayout layout;
    const PlacedMarker m = layout.update({o}, cam, {})[0];
    ASSERT_TRUE(m.hasBounds);
    EXPECT_LT(m.boundsMin.x, m.screen.x);
    EXPECT_GT(m.boundsMax.x, m.screen.x);
    EXPECT_LT(m.boundsMin.y, m.screen.y);
    EXPECT_GT(m.boundsMax.y, m.screen.y);
    // The near face (z = -18) spans 1 m either side: 2 m at 18 m with a 60 degree fov, 720 px.
    const float pxPerMetreAt18 = 360.0f / (18.0f * std::tan(glm::radians(30.0f)));
    EXPECT_NEAR(m.boundsMax.x - m.boundsMin.x, 2.0f * pxPerMetreAt18, 0.5f);
    EXPECT_GE(m.label.y, m.boundsMax.y);
}

TEST(MarkerLayout, BehindLeftTargetGivesALeftEdgeArrowPointingLeft) {
    MarkerLayout layout;
    const PlacedMarker m =
        layout.update({object("hazard", kEye + glm::vec3(-10.0f, 0.0f, 5.0f))}, camera(), {})[0];
    EXPECT_EQ(m.state, MarkerState::Behind);
    EXPECT_TRUE(m.visible);
    EXPECT_EQ(m.edge, BorderEdge::Left);
    EXPECT_NEAR(std::fabs(m.angle), kPi, 1e-3f); // pointing left
    EXPECT_FLOAT_EQ(m.arrow.x, 0.0f);
    EXPECT_NEAR(m.arrow.y, 360.0f, 0.5f);
    // The label lies inward, to the right of the arrow.
    EXPECT_GT(m.label.x, m.arrow.x);
}

TEST(MarkerLayout, ArrowAngleIsTheDirectionsAngle) {
    std::vector<TrackedObject> objects;
    for (int i = 0; i < 3600; ++i) { // every 0.1 degree around the eye, some above and below
        const float a = glm::radians(0.1f * float(i));
        objects.push_back(
            object("o" + std::to_string(i),
                   kEye + glm::vec3(std::sin(a), 0.01f * float(i % 41 - 20), -std::cos(a))));
    }
    MarkerLayout layout;
    int arrows = 0;
    for (const PlacedMarker& m : layout.update(objects, camera(), {})) {
        if (m.state == MarkerState::Outside || m.state == MarkerState::Behind) {
            ++arrows;
            EXPECT_LT(wrappedDifference(m.angle, std::atan2(m.direction.y, m.direction.x)), 2e-5f);
        }
    }
    EXPECT_GT(arrows, 2000);
}

TEST(MarkerLayout, ArrowAngleVariesContinuouslyAsATargetCirclesTheCamera) {
    // A circle 30 degrees above the horizon: it never passes straight behind, where any arrow
    // must change its mind.
    const HudCamera cam = camera();
    MarkerLayout layout;
    const float elevation = glm::radians(30.0f);
    float previous = 0.0f;
    bool hadPrevious = false;
    int arrows = 0;
    float worst = 0.0f;
    for (int step = 0; step <= 360; ++step) {
        const float a = glm::radians(float(step));
        const glm::vec3 p =
            kEye + 30.0f * glm::vec3(std::sin(a) * std::cos(elevation), std::sin(elevation),
                                     -std::cos(a) * std::cos(elevation));
        const PlacedMarker m = layout.update({object("t", p)}, cam, {})[0];
        const bool arrow = m.state == MarkerState::Outside || m.state == MarkerState::Behind;
        if (arrow && hadPrevious) {
            worst = std::max(worst, wrappedDifference(m.angle, previous));
        }
        hadPrevious = arrow;
        previous = m.angle;
        arrows += arrow ? 1 : 0;
    }
    EXPECT_GT(arrows, 250); // most of the circle is off screen
    EXPECT_LT(glm::degrees(worst), 3.0f);
}

TEST(MarkerLayout, BehindTargetDoesNotFlipSidesWhileNearlyStraightBehind) {
    // At eye height, straight behind, the raw direction is left on one side and right on the
    // other. The target comes from behind-left, wobbles +/-0.5 degrees across straight behind for
    // 40 frames, then leaves on the right: the arrow points left until it has left the cone, and
    // turns once.
    const HudCamera cam = camera();
    MarkerLayout layout;
    std::vector<float> degrees;
    for (int tenth = 1700; tenth <= 1795; tenth += 5) {
        degrees.push_back(0.1f * float(tenth));
    }
    for (int k = 0; k < 40; ++k) {
        degrees.push_back(k % 2 ? 180.5f : 179.5f);
    }
    for (int tenth = 1800; tenth <= 1900; tenth += 5) {
        degrees.push_back(0.1f * float(tenth));
    }
    int flips = 0;
    float previous = 0.0f;
    for (std::size_t k = 0; k < degrees.size(); ++k) {
        const float a = glm::radians(degrees[k]);
        const PlacedMarker m = layout.update(
            {object("t", kEye + 30.0f * glm::vec3(-std::sin(a), 0.0f, -std::cos(a)))}, cam, {})[0];
        ASSERT_EQ(m.state, MarkerState::Behind);
        if (k > 0 && wrappedDifference(m.angle, previous) > glm::radians(10.0f)) {
            ++flips;
        }
        if (degrees[k] < 183.0f) {
            EXPECT_GT(std::fabs(m.angle), glm::radians(90.0f)) << degrees[k] << " degrees";
        }
        previous = m.angle;
    }
    EXPECT_EQ(flips, 1);
    EXPECT_LT(std::fabs(previous), glm::radians(90.0f)); // pointing right at the end
}

TEST(MarkerLayout, HysteresisMatchesProjectAndClipStableFrameByFrame) {
    // Targets near the borders, near straight behind and elsewhere, a camera turning back and
    // forth by fractions of a pixel: the layout's shortcut past stabilise() must change nothing.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<TrackedObject> objects;
    for (int i = 0; i < 600; ++i) {
        const float a = i % 3 == 0   ? glm::radians(180.0f + 10.0f * u(rng)) // near behind
                        : i % 3 == 1 ? glm::radians(45.0f + 3.0f * u(rng))   // near an edge
                                     : glm::radians(180.0f * u(rng));
        const float r = 20.0f + 10.0f * u(rng);
        objects.push_back(
            object("o" + std::to_string(i),
                   kEye + glm::vec3(-r * std::sin(a), 3.0f * u(rng), -r * std::cos(a))));
    }
    MarkerLayoutOptions options;
    options.safeArea = {16.0f, 16.0f, 16.0f, 16.0f};
    ClipOptions clip;
    clip.safeArea = options.safeArea;
    clip.insideMarginPx = -16.0f;
    MarkerLayout layout;
    std::vector<MarkerHysteresis> reference(objects.size());
    for (int frame = 0; frame < 200; ++frame) {
        const HudCamera cam = camera(4.0f * std::sin(0.05f * float(frame)) + 0.01f * u(rng));
        const auto& markers = layout.update(objects, cam, options);
        for (std::size_t i = 0; i < objects.size(); ++i) {
            const ClipResult r = projectAndClipStable(reference[i], objects[i].position,
                                                      cam.viewProj, cam.viewport, clip);
            const PlacedMarker& m = markers[i];
            ASSERT_EQ(m.screen, r.screen) << "frame " << frame << " object " << i;
            ASSERT_EQ(m.direction, r.direction) << "frame " << frame << " object " << i;
            ASSERT_EQ(m.state == MarkerState::Inside, r.wasInside) << "frame " << frame;
        }
    }
}

// The marker of a target near the right edge while the camera turns slowly left, at 60 fps.
void expectContinuousCrossing(float margin) {
    MarkerLayoutOptions options;
    options.safeArea = {margin, margin, margin, margin};
    MarkerLayout layout;
    const TrackedObject target = object("w", kEye + glm::vec3(17.0f, 0.5f, -20.0f));
    glm::vec2 previous{0.0f};
    float worst = 0.0f;
    bool wasInside = false, wentOutside = false;
    for (int frame = 0; frame < 600; ++frame) {
        const float yaw = 0.05f * float(frame); // 3 degrees per second
        const PlacedMarker m = layout.update({target}, camera(yaw), options)[0];
        ASSERT_TRUE(m.visible);
        const bool inside = m.state == MarkerState::Inside;
        wasInside = wasInside || inside;
        wentOutside = wentOutside || (wasInside && !inside);
        if (frame > 0) {
            worst = std::max(worst, glm::length(shownAt(m) - previous));
        }
        previous = shownAt(m);
    }
    EXPECT_TRUE(wasInside && wentOutside) << "the target must cross the border";
    EXPECT_LT(worst, 3.0f) << "margin " << margin;
}

TEST(MarkerLayout, TargetCrossingTheBorderMovesContinuously) {
    expectContinuousCrossing(0.0f);
    expectContinuousCrossing(32.0f);
}

TEST(MarkerLayout, BorderHysteresisIsKeptPerIdWhateverTheOrder) {
    // Target jittering +/-0.3 px across the safe border: it keeps its first state even when the
    // list is reordered and grows every frame.
    const HudCamera cam = camera();
    const float pxPerMetre = 360.0f / (20.0f * std::tan(glm::radians(30.0f))); // at 20 m
    const float edgeX = 640.0f / pxPerMetre; // metres from the centre line to the right edge
    MarkerLayout layout;
    std::vector<TrackedObject> others;
    for (int i = 0; i < 8; ++i) {
        others.push_back(object("o" + std::to_string(i), kEye + glm::vec3(i - 4, 0, -30)));
    }
    for (int frame = 0; frame < 40; ++frame) {
        const float jitter = (frame % 2 ? 0.3f : -0.3f) / pxPerMetre;
        std::vector<TrackedObject> objects(others.begin(), others.begin() + frame % 8);
        objects.push_back(object("edge", kEye + glm::vec3(edgeX + jitter, 0.0f, -20.0f)));
        if (frame % 3 == 0) {
            std::reverse(objects.begin(), objects.end());
        }
        const auto& markers = layout.update(objects, cam, {});
        const auto it = std::find_if(objects.begin(), objects.end(),
                                     [](const TrackedObject& o) { return o.id == "edge"; });
        const PlacedMarker& m = markers[std::size_t(it - objects.begin())];
        EXPECT_EQ(m.state, MarkerState::Inside) << "frame " << frame;
    }
}

// N targets along one ray from the eye, off screen to the left: their arrows all want the same
// point of the border.
std::vector<TrackedObject> crowdOnTheLeft(int n) {
    std::vector<TrackedObject> objects;
    for (int i = 0; i < n; ++i) {
        const float distance = 10.0f + 3.0f * float((i * 7) % n);
        objects.push_back(object("t" + std::to_string(i),
                                 kEye + distance * glm::normalize(glm::vec3(-1.0f, 0.1f, -0.3f)),
                                 i % 3));
    }
    return objects;
}

TEST(MarkerLayout, StackingSpreadsOverlappingArrowsInRankOrder) {
    const int n = 9;
    const std::vector<TrackedObject> objects = crowdOnTheLeft(n);
    MarkerLayoutOptions options;
    options.arrowSize = 20.0f;
    MarkerLayout layout;
    const auto& markers = layout.update(objects, camera(), options);
    ASSERT_EQ(layout.visibleOrder().size(), std::size_t(n));
    // Rank order: priority, then distance.
    for (std::size_t k = 1; k < layout.visibleOrder().size(); ++k) {
        const TrackedObject& a = objects[layout.visibleOrder()[k - 1]];
        const TrackedObject& b = objects[layout.visibleOrder()[k]];
        EXPECT_TRUE(a.priority > b.priority ||
                    (a.priority == b.priority && markers[layout.visibleOrder()[k - 1]].distance <=
                                                     markers[layout.visibleOrder()[k]].distance));
    }
    float previousOffset = -1.0f;
    for (std::uint32_t i : layout.visibleOrder()) {
        const PlacedMarker& m = markers[i];
        ASSERT_EQ(m.edge, BorderEdge::Left);
        EXPECT_FLOAT_EQ(m.arrow.x, 0.0f);                                     // still on the border
        EXPECT_NEAR(m.angle, markers[layout.visibleOrder()[0]].angle, 1e-4f); // angle kept
        const float offset = std::fabs(m.arrow.y - m.screen.y);
        EXPECT_GE(offset, previousOffset - 1e-3f); // better ranks sit nearer their own point
        previousOffset = offset;
        for (std::uint32_t j : layout.visibleOrder()) {
            if (j != i) {
                EXPECT_GE(std::fabs(markers[j].arrow.y - m.arrow.y), 20.0f - 1e-3f);
            }
        }
    }
    EXPECT_EQ(markers[layout.visibleOrder()[0]].arrow, markers[layout.visibleOrder()[0]].screen);
    EXPECT_GT(previousOffset, 3.0f * 20.0f); // they really were spread
}

TEST(MarkerLayout, StackedArrowsLeaveRoomForTheirLabels) {
    MarkerLayoutOptions options;
    options.arrowSize = 10.0f;
    options.labelHeight = 22.0f;
    for (bool labels : {true, false}) {
        options.labels = labels;
        MarkerLayout layout;
        const auto& markers = layout.update(crowdOnTheLeft(6), camera(), options);
        std::vector<float> ys;
        for (std::uint32_t i : layout.visibleOrder()) {
            ys.push_back(markers[i].arrow.y);
        }
        ASSERT_EQ(ys.size(), 6u);
        std::sort(ys.begin(), ys.end());
        float closest = 1e9f;
        for (std::size_t k = 1; k < ys.size(); ++k) {
            closest = std::min(closest, ys[k] - ys[k - 1]);
        }
        EXPECT_NEAR(closest, labels ? 22.0f : 10.0f, 1e-3f) << (labels ? "labels" : "none");
    }
}

TEST(MarkerLayout, StackingIsDeterministicAcrossRunsAndInputOrders) {
    const std::vector<TrackedObject> objects = crowdOnTheLeft(12);
    MarkerLayoutOptions options;
    MarkerLayout reference;
    const std::vector<PlacedMarker> expected = reference.update(objects, camera(), options);
    std::mt19937 rng(7);
    for (int run = 0; run < 5; ++run) {
        std::vector<std::size_t> order(objects.size());
        for (std::size_t i = 0; i < order.size(); ++i) {
            order[i] = i;
        }
        std::shuffle(order.begin(), order.end(), rng);
        std::vector<TrackedObject> shuffled;
        for (std::size_t i : order) {
            shuffled.push_back(objects[i]);
        }
        MarkerLayout layout;
        const auto& markers = layout.update(shuffled, camera(), options);
        for (std::size_t k = 0; k < order.size(); ++k) {
            EXPECT_EQ(markers[k].arrow, expected[order[k]].arrow) << shuffled[k].id;
            EXPECT_EQ(markers[k].rank, expected[order[k]].rank) << shuffled[k].id;
        }
    }
}

TEST(MarkerLayout, StackingDropsArrowsOnlyWhenTheBorderIsFull) {
    // 1280x720 with 100 px arrows: at most 2 * (1280 + 720) / 100 = 40 fit.
    MarkerLayoutOptions options;
    options.arrowSize = 100.0f;
    MarkerLayout layout;
    const auto& markers = layout.update(crowdOnTheLeft(60), camera(), options);
    int shown = 0, crowded = 0;
    for (const PlacedMarker& m : markers) {
        shown += m.visible ? 1 : 0;
        crowded += m.crowded ? 1 : 0;
        EXPECT_NE(m.visible, m.crowded);
    }
    EXPECT_GE(shown, 19); // each arrow takes at most 2 spacings of border
    EXPECT_LE(shown, 40);
    EXPECT_EQ(shown + crowded, 60);
}

TEST(MarkerLayout, RankingIsPriorityThenDistanceThenIdForManyObjects) {
    // 400 objects, ahead of the camera, in mirrored pairs (equal distances) and with few
    // priorities, so there are many ties; any input order gives the same ranking.
    std::vector<TrackedObject> objects;
    for (int i = 0; i < 200; ++i) {
        const float x = 0.05f * float(i % 50), z = -20.0f - float(i % 7);
        objects.push_back(object("L" + std::to_string(i), kEye + glm::vec3(-x, 0, z), i % 3));
        objects.push_back(object("R" + std::to_string(i), kEye + glm::vec3(x, 0, z), i % 3));
    }
    MarkerLayoutOptions options;
    options.maxMarkers = 1000;
    std::mt19937 rng(11);
    for (int run = 0; run < 3; ++run) {
        std::shuffle(objects.begin(), objects.end(), rng);
        MarkerLayout layout;
        const auto& markers = layout.update(objects, camera(), options);
        std::vector<std::uint32_t> expected(objects.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            expected[i] = std::uint32_t(i);
        }
        std::sort(expected.begin(), expected.end(), [&](std::uint32_t a, std::uint32_t b) {
            if (objects[a].priority != objects[b].priority) {
                return objects[a].priority > objects[b].priority;
            }
            if (markers[a].distance != markers[b].distance) {
                return markers[a].distance < markers[b].distance;
            }
            return objects[a].id < objects[b].id;
        });
        EXPECT_EQ(layout.visibleOrder(), expected);
        options.maxMarkers = 150; // the selection path: the best 150 of the same order
        layout.update(objects, camera(), options);
        expected.resize(150);
        EXPECT_EQ(layout.visibleOrder(), expected);
        options.maxMarkers = 1000;
    }
}

TEST(MarkerLayout, MaxMarkersKeepsTheHighestPriorityOnes) {
    std::vector<TrackedObject> objects;
    for (int i = 0; i < 20; ++i) {
        const int priority = (i * 13) % 20; // every priority once, shuffled
        objects.push_back(object("o" + std::to_string(i),
                                 kEye + glm::vec3(float(i - 10), 0.0f, -40.0f), priority));
    }
    MarkerLayoutOptions options;
    options.maxMarkers = 5;
    MarkerLayout layout;
    const auto& markers = layout.update(objects, camera(), options);
    int visible = 0;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        EXPECT_EQ(markers[i].visible, objects[i].priority >= 15) << objects[i].id;
        visible += markers[i].visible ? 1 : 0;
    }
    EXPECT_EQ(visible, 5);
    EXPECT_EQ(objects[layout.visibleOrder()[0]].priority, 19);
    options.maxMarkers = 0;
    layout.update(objects, camera(), options);
    EXPECT_TRUE(layout.visibleOrder().empty());
}

TEST(MarkerLayout, AlphaFadesWithDistance) {
    MarkerLayoutOptions options;
    options.fadeStart = 100.0f;
    options.fadeEnd = 300.0f;
    options.fadeMinAlpha = 0.2f;
    const std::vector<TrackedObject> objects = {object("near", kEye + glm::vec3(0, 0, -50)),
                                                object("mid", kEye + glm::vec3(0, 0, -200)),
                                                object("far", kEye + glm::vec3(0, 0, -500))};
    MarkerLayout layout;
    const auto& markers = layout.update(objects, camera(), options);
    EXPECT_FLOAT_EQ(markers[0].alpha, 1.0f);
    EXPECT_NEAR(markers[1].alpha, 0.6f, 1e-5f);
    EXPECT_FLOAT_EQ(markers[2].alpha, 0.2f);
    EXPECT_TRUE(markers[2].visible);
    options.fadeMinAlpha = 0.0f;
    const auto& faded = layout.update(objects, camera(), options);
    EXPECT_FALSE(faded[2].visible);
    EXPECT_TRUE(faded[1].visible);
}

TEST(MarkerLayout, OcclusionModesHideDimOrShow) {
    const std::vector<TrackedObject> objects = {object("seen", kEye + glm::vec3(-1, 0, -20)),
                                                object("hidden", kEye + glm::vec3(1, 0, -20)),
                                                object("offscreen", kEye + glm::vec3(0, 0, 20))};
    const std::vector<std::uint8_t> occluded = {0, 1, 1};
    MarkerLayoutOptions options;
    MarkerLayout layout;
    for (OcclusionMode mode : {OcclusionMode::Hide, OcclusionMode::Dim, OcclusionMode::Show}) {
        options.occlusion = mode;
        const auto& m = layout.update(objects, camera(), options, occluded);
        EXPECT_EQ(m[0].state, MarkerState::Inside);
        EXPECT_EQ(m[1].state, MarkerState::Occluded);
        EXPECT_EQ(m[2].state, MarkerState::Behind); // occlusion is for on-screen markers only
        EXPECT_TRUE(m[0].visible);
        EXPECT_TRUE(m[2].visible);
        EXPECT_FLOAT_EQ(m[2].alpha, 1.0f);
        switch (mode) {
        case OcclusionMode::Hide:
            EXPECT_FALSE(m[1].visible);
            break;
        case OcclusionMode::Dim:
            EXPECT_TRUE(m[1].visible);
            EXPECT_FLOAT_EQ(m[1].alpha, options.occludedAlpha);
            break;
        case OcclusionMode::Show:
            EXPECT_TRUE(m[1].visible);
            EXPECT_FLOAT_EQ(m[1].alpha, 1.0f);
            break;
        }
    }
    // Without occlusion input nothing is occluded.
    EXPECT_EQ(layout.update(objects, camera(), options)[1].state, MarkerState::Inside);
}

TEST(MarkerLayout, ArrowsStayInsideTheSafeArea) {
    MarkerLayoutOptions options;
    options.safeArea = {40.0f, 30.0f, 50.0f, 20.0f};
    std::vector<TrackedObject> objects;
    for (int i = 0; i < 72; ++i) { // all around the camera, some above and below
        const float a = glm::radians(5.0f * float(i));
        objects.push_back(object(
            "o" + std::to_string(i),
            kEye + glm::vec3(50.0f * std::sin(a), float(i % 7 - 3) * 8.0f, -50.0f * std::cos(a))));
    }
    MarkerLayout layout;
    const auto& markers = layout.update(objects, camera(), options);
    int arrows = 0;
    for (const PlacedMarker& m : markers) {
        if (!m.visible || m.state == MarkerState::Inside) {
            continue;
        }
        ++arrows;
        EXPECT_GE(m.arrow.x, 40.0f);
        EXPECT_LE(m.arrow.x, 1280.0f - 50.0f);
        EXPECT_GE(m.arrow.y, 30.0f);
        EXPECT_LE(m.arrow.y, 720.0f - 20.0f);
        const bool onBorder =
            m.arrow.x == 40.0f || m.arrow.x == 1230.0f || m.arrow.y == 30.0f || m.arrow.y == 700.0f;
        EXPECT_TRUE(onBorder) << m.arrow.x << ", " << m.arrow.y;
    }
    EXPECT_GT(arrows, 40);
    // A point inside the viewport but within the (equal) margin is shown as an arrow.
    options.safeArea = {24.0f, 24.0f, 24.0f, 24.0f};
    const float pxPerMetre = 360.0f / (20.0f * std::tan(glm::radians(30.0f))); // at 20 m
    const glm::vec3 inMargin = kEye + glm::vec3((640.0f - 10.0f) / pxPerMetre, 0.0f, -20.0f);
    const PlacedMarker m = layout.update({object("m", inMargin)}, camera(), options)[0];
    EXPECT_EQ(m.state, MarkerState::Outside);
    EXPECT_EQ(m.edge, BorderEdge::Right);
    EXPECT_FLOAT_EQ(m.arrow.x, 1280.0f - 24.0f);
}

TEST(MarkerLayout, DegenerateViewportsAndNonFiniteInputStayFinite) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<TrackedObject> objects = crowdOnTheLeft(5);
    objects.push_back(object("nan", glm::vec3(nan, 0.0f, -10.0f)));
    objects.push_back(object("inf", glm::vec3(0.0f, inf, -10.0f)));
    objects.push_back(object("ahead", kEye + glm::vec3(0, 0, -10)));
    objects.back().halfExtent = glm::vec3(nan, 1.0f, 1.0f);
    objects.push_back(object("huge", kEye + glm::vec3(0, 0, -10)));
    objects.back().halfExtent = glm::vec3(1e30f);
    objects.push_back(object("nan", glm::vec3(1.0f, 0.0f, -10.0f))); // duplicate id
    MarkerLayoutOptions options;
    options.fadeStart = nan;
    options.arrowSize = inf;
    MarkerLayoutOptions sane;
    MarkerLayout layout;
    for (Viewport v : {Viewport{0, 0, 1, 1}, Viewport{0, 0, 0, 0}, Viewport{0, 0, 1280, 720},
                       Viewport{0, 0, nan, 720}}) {
        for (const MarkerLayoutOptions* o : {&sane, &options}) {
            for (int frame = 0; frame < 3; ++frame) {
                const auto& markers = layout.update(objects, camera(0.0f, v), *o);
                ASSERT_EQ(markers.size(), objects.size());
                for (const PlacedMarker& m : markers) {
                    EXPECT_TRUE(allFinite(m)) << v.width << "x" << v.height;
                    EXPECT_TRUE(!m.visible || m.valid);
                }
                if (!(v.width > 0.0f)) {
                    EXPECT_TRUE(layout.visibleOrder().empty());
                }
                EXPECT_FALSE(markers[5].visible); // NaN position
                EXPECT_FALSE(markers[6].visible); // Inf position
            }
        }
    }
    HudCamera broken = camera();
    broken.viewProj[1][1] = nan;
    for (const PlacedMarker& m : layout.update(objects, broken, sane)) {
        EXPECT_TRUE(allFinite(m));
        EXPECT_FALSE(m.visible);
    }
    EXPECT_TRUE(layout.update({}, camera(), sane).empty());
}

} // namespace
} // namespace cliphud::test
