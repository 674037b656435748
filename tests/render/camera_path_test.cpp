// Camera path math: keys are hit exactly, the spline and the orientations stay finite and
// continuous in the hard cases (coincident keys, zero-length segments, antipodal quaternions,
// half turns, times outside the range, the loop seam, 1e7 m coordinates), and events change
// settings as a function of path time.

#include "render/path/camera_path.h"
#include "render/path/path_events.h"
#include "render/path/path_playback.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace cliphud::test {
namespace {

PathKey key(double t, glm::dvec3 eye, glm::dvec3 target, double fov = 60.0) {
    PathKey k;
    k.t = t;
    k.eye = eye;
    k.target = target;
    k.fovDegrees = fov;
    return k;
}

PathKey keyQ(double t, glm::dvec3 eye, glm::dquat q) {
    PathKey k;
    k.t = t;
    k.eye = eye;
    k.orientation = q;
    return k;
}

bool finitePose(const CameraPose& p) {
    return std::isfinite(p.eye.x) && std::isfinite(p.eye.y) && std::isfinite(p.eye.z) &&
           std::isfinite(p.orientation.w) && std::isfinite(p.orientation.x) &&
           std::isfinite(p.orientation.y) && std::isfinite(p.orientation.z) &&
           std::isfinite(p.fovY) && std::abs(glm::length(p.orientation) - 1.0) < 1e-9;
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
    double c = glm::dot(glm::normalize(a), glm::normalize(b));
    return std::acos(std::clamp(c, -1.0, 1.0));
}

// A gentle S through four points with a target ahead, the base of several tests.
CameraPath sPath() {
    CameraPath p;
    p.keys = {key(0, {0, 2, 0}, {0, 2, -10}), key(2, {3, 2, -20}, {3, 2, -30}),
              key(4, {-2, 3, -40}, {-2, 3, -50}), key(6, {0, 2, -60}, {0, 2, -70})};
    return p;
}

// Largest step between samples and largest turn of the view over [t0, t1].
struct Smoothness {
    double maxStep = 0.0;
    double maxTurn = 0.0;
    bool finite = true;
};
Smoothness sample(const PathEvaluator& e, double t0, double t1, int n = 2000) {
    Smoothness s;
    CameraPose prev = e.at(t0);
    for (int i = 1; i <= n; ++i) {
        CameraPose p = e.at(t0 + (t1 - t0) * i / n);
        s.finite = s.finite && finitePose(p);
        s.maxStep = std::max(s.maxStep, glm::length(p.eye - prev.eye));
        s.maxTurn = std::max(s.maxTurn, angleBetween(p.forward(), prev.forward()));
        prev = p;
    }
    return s;
}

TEST(CameraPath, KeysAreHitExactly) {
    CameraPath p = sPath();
    PathEvaluator e(p);
    for (const PathKey& k : p.keys) {
        CameraPose pose = e.at(k.t);
        EXPECT_LT(glm::length(pose.eye - k.eye), 1e-12);
        EXPECT_LT(angleBetween(pose.forward(), *k.target - k.eye), 1e-7);
        EXPECT_NEAR(pose.fovY, glm::radians(k.fovDegrees), 1e-12);
    }
}

TEST(CameraPath, CoincidentKeysChangeNothing) {
    // A key repeated exactly (same time, same pose) gives the same curve as the key once.
    CameraPath once = sPath();
    CameraPath twice = once;
    twice.keys.insert(twice.keys.begin() + 2, twice.keys[2]);
    PathEvaluator a(once);
    PathEvaluator b(twice);
    for (double t = -1.0; t <= 7.0; t += 0.01) {
        CameraPose pa = a.at(t);
        CameraPose pb = b.at(t);
        ASSERT_TRUE(finitePose(pb)) << t;
        EXPECT_LT(glm::length(pa.eye - pb.eye), 1e-9) << t;
        EXPECT_LT(angleBetween(pa.forward(), pb.forward()), 1e-7) << t;
    }
}

TEST(CameraPath, KeysAtTheSameTimeAreACut) {
    CameraPath p = sPath();
    PathKey jump = key(2, {100, 5, 100}, {100, 5, 90});
    p.keys.insert(p.keys.begin() + 2, jump);
    PathEvaluator e(p);
    EXPECT_TRUE(sample(e, 0, 6).finite);
    EXPECT_LT(glm::length(e.at(2.0).eye - jump.eye), 1e-12); // the later key wins at t = 2
    EXPECT_LT(glm::length(e.at(2.0 - 1e-9).eye - p.keys[1].eye), 1e-6);
}

TEST(CameraPath, ZeroLengthSegmentHoldsStillAndTurns) {
    CameraPath p;
    p.keys = {key(0, {0, 2, 10}, {0, 2, 0}), keyQ(1, {0, 2, 0}, glm::dquat(1, 0, 0, 0)),
              keyQ(3, {0, 2, 0}, glm::angleAxis(glm::half_pi<double>(), glm::dvec3(0, 1, 0))),
              key(4, {-10, 2, 0}, {-20, 2, 0})};
    PathEvaluator e(p);
    for (double t = 1.0; t <= 3.0; t += 0.01) {
        CameraPose pose = e.at(t);
        ASSERT_TRUE(finitePose(pose)) << t;
        EXPECT_LT(glm::length(pose.eye - glm::dvec3(0, 2, 0)), 1e-12) << t;
    }
    // The view turns from -Z to -X during the hold, and the neighbouring segments stay smooth.
    EXPECT_LT(angleBetween(e.at(3.0).forward(), {-1, 0, 0}), 1e-7);
    Smoothness s = sample(e, 0, 4);
    EXPECT_TRUE(s.finite);
    EXPECT_LT(s.maxStep, 0.05);
}

TEST(CameraPath, HoldIsStillWhenTheNeighboursTurn) {
    // Two equal keys between keys that look elsewhere: the camera must not move at all.
    CameraPath p;
    p.keys = {key(0, {0, 2, 0}, {10, 2, 0}), key(1, {0, 2, -4}, {0, 2, 20}),
              key(3, {0, 2, -4}, {0, 2, 20}), key(4, {5, 2, -8}, {-10, 2, -8})};
    PathEvaluator e(p);
    CameraPose start = e.at(1.0);
    for (double t = 1.0; t <= 3.0; t += 0.01) {
        CameraPose pose = e.at(t);
        EXPECT_EQ(pose.eye, start.eye) << t;
        EXPECT_LT(angleBetween(pose.forward(), start.forward()), 1e-12) << t;
    }
}

TEST(CameraPath, AntipodalQuaternionsDoNotSpin) {
    // q and -q are the same rotation: the camera must not turn at all between them.
    glm::dquat q = glm::angleAxis(0.7, glm::normalize(glm::dvec3(0.2, 1, 0.1)));
    CameraPath p;
    p.keys = {keyQ(0, {0, 0, 0}, q), keyQ(1, {0, 0, -5}, -q), keyQ(2, {0, 0, -10}, q),
              keyQ(3, {0, 0, -15}, -q)};
    PathEvaluator e(p);
    glm::dvec3 f = q * glm::dvec3(0, 0, -1);
    for (double t = 0.0; t <= 3.0; t += 0.005) {
        CameraPose pose = e.at(t);
        ASSERT_TRUE(finitePose(pose)) << t;
        EXPECT_LT(angleBetween(pose.forward(), f), 1e-7) << t;
    }
}

TEST(CameraPath, HalfTurnStaysLevelAndTurnsOneWay) {
    // 180 degrees of yaw between two keys (quaternions at a right angle in 4D, dot = 0).
    CameraPath p;
    p.keys = {keyQ(0, {0, 2, 0}, glm::dquat(1, 0, 0, 0)),
              keyQ(2, {0, 2, -10}, glm::angleAxis(glm::pi<double>(), glm::dvec3(0, 1, 0)))};
    PathEvaluator e(p);
    double previousYaw = 0.0;
    for (int i = 0; i <= 200; ++i) {
        double t = i / 100.0;
        CameraPose pose = e.at(t);
        ASSERT_TRUE(finitePose(pose)) << t;
        EXPECT_NEAR(pose.forward().y, 0.0, 1e-9) << t; // no pitch
        EXPECT_NEAR(pose.up().y, 1.0, 1e-9) << t;      // no roll, never upside down
        glm::dvec3 f = pose.forward();
        double yaw = std::abs(std::atan2(f.x, -f.z)); // 0 .. pi
        EXPECT_GE(yaw, previousYaw - 1e-9) << t;
        previousYaw = yaw;
    }
    EXPECT_NEAR(previousYaw, glm::pi<double>(), 1e-6);
    // The same with targets: looking ahead, then looking back.
    CameraPath back;
    back.keys = {key(0, {0, 2, 0}, {0, 2, -10}), key(1, {0, 2, -5}, {0, 2, 10})};
    Smoothness s = sample(PathEvaluator(back), 0, 1);
    EXPECT_TRUE(s.finite);
    EXPECT_LT(s.maxTurn, 0.01);
}

TEST(CameraPath, TimesBeforeAndAfterTheRangeHoldTheEnds) {
    CameraPath p = sPath();
    PathEvaluator e(p);
    for (double t : {-1e9, -5.0, -1e-9, 0.0}) {
        EXPECT_LT(glm::length(e.at(t).eye - p.keys.front().eye), 1e-12) << t;
    }
    for (double t : {6.0, 6.0 + 1e-9, 100.0, 1e12}) {
        EXPECT_LT(glm::length(e.at(t).eye - p.keys.back().eye), 1e-12) << t;
    }
    for (double t : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
        EXPECT_TRUE(finitePose(e.at(t)));
    }
    // Looping paths wrap instead.
    p.loop = true;
    PathEvaluator l(p);
    EXPECT_LT(glm::length(l.at(l.end() + 1.0).eye - l.at(l.start() + 1.0).eye), 1e-9);
    EXPECT_LT(glm::length(l.at(l.start() - 1.0).eye - l.at(l.end() - 1.0).eye), 1e-9);
    EXPECT_TRUE(finitePose(l.at(1e15)));
}

TEST(CameraPath, LoopSeamIsContinuousInPositionAndDirection) {
    // A closed circuit; the last key is not repeated, so the path closes itself.
    CameraPath p;
    for (int i = 0; i < 6; ++i) {
        double a = glm::two_pi<double>() * i / 6.0;
        glm::dvec3 eye(20 * std::cos(a), 2, 20 * std::sin(a));
        glm::dvec3 ahead(20 * std::cos(a + 0.3), 2, 20 * std::sin(a + 0.3));
        p.keys.push_back(key(2.0 * i, eye, ahead));
    }
    p.loop = true;
    PathEvaluator e(p);
    EXPECT_NEAR(e.end() - e.start(), 12.0, 1e-12); // one average segment closes the loop
    double h = 1e-5;
    for (double seam : {e.start(), e.end()}) {
        CameraPose before = e.at(seam - h);
        CameraPose at = e.at(seam);
        CameraPose after = e.at(seam + h);
        EXPECT_LT(glm::length(after.eye - before.eye), 1e-3);
        EXPECT_LT(glm::length(at.eye - p.keys[0].eye), 1e-12);
        // Direction of travel on both sides of the seam.
        glm::dvec3 vBefore = at.eye - e.at(seam - 2 * h).eye;
        glm::dvec3 vAfter = e.at(seam + 2 * h).eye - at.eye;
        EXPECT_LT(angleBetween(vBefore, vAfter), 1e-3);
        EXPECT_LT(angleBetween(before.forward(), after.forward()), 1e-3);
    }
    Smoothness s = sample(e, -12, 24, 20000);
    EXPECT_TRUE(s.finite);
    EXPECT_LT(s.maxTurn, 0.01);
    EXPECT_LT(s.maxStep, 0.05);
}

TEST(CameraPath, HugeCoordinatesStayPreciseAndSmooth) {
    const double o = 1e7;
    CameraPath p;
    p.keys = {key(0, {o, 2, o}, {o, 2, o - 10}), key(1, {o, 2, o - 1}, {o, 2, o - 11}),
              key(2, {o, 2, o - 2}, {o, 2, o - 12}),
              key(3, {o + 0.5, 2, o - 3}, {o + 0.5, 2, o - 13})};
    PathEvaluator e(p);
    // The same path near the origin: the far one is the near one moved, to a micrometre.
    CameraPath near = p;
    for (PathKey& k : near.keys) {
        k.eye -= glm::dvec3(o, 0, o);
        *k.target -= glm::dvec3(o, 0, o);
    }
    PathEvaluator n(near);
    for (int i = 0; i <= 300; ++i) {
        double t = i / 100.0;
        glm::dvec3 moved = e.at(t).eye - glm::dvec3(o, 0, o);
        EXPECT_LT(glm::length(moved - n.at(t).eye), 1e-6) << t;
        EXPECT_LT(angleBetween(e.at(t).forward(), n.at(t).forward()), 1e-9) << t;
    }
    // No steps from rounding: 1000 samples per metre move by about a millimetre each.
    double lastZ = e.at(0).eye.z;
    for (int i = 1; i <= 3000; ++i) {
        CameraPose pose = e.at(i / 1000.0);
        ASSERT_TRUE(finitePose(pose));
        double dz = lastZ - pose.eye.z;
        EXPECT_GT(dz, 0.0) << i;
        EXPECT_LT(dz, 3e-3) << i;
        lastZ = pose.eye.z;
    }
    // The float camera still looks the right way: its target is formed in double.
    Camera c = e.at(0.5).camera();
    glm::dvec3 dir = glm::dvec3(c.target) - glm::dvec3(c.eye);
    EXPECT_LT(angleBetween(dir, {0, 0, -1}), 0.2);
}

TEST(CameraPath, OneKeyFarBeyondTheOthersStaysFinite) {
    // Found by fuzz_path_file: a looping drive with one key moved to 1e33 m. p3 - p2 formed as
    // (p3 - p1) - (p2 - p1) with p1 that far out cancelled to zero and made the tangent NaN.
    // Path files now refuse coordinates past 1e12 m; the evaluator must not need that.
    for (double far : {1e12, 1e33}) {
        CameraPath p = sPath();
        p.loop = true;
        p.keys.push_back(key(8, {1.9, 4, far}, {1.6, 0.5, -50}));
        PathEvaluator e(p);
        Smoothness s = sample(e, e.start(), e.end(), 4000);
        EXPECT_TRUE(s.finite) << far;
        // Away from the far key the path is still the S: its keys are hit exactly.
        EXPECT_LT(glm::length(e.at(2.0).eye - glm::dvec3(3, 2, -20)), 1e-9) << far;
    }
}

TEST(CameraPath, CentripetalSplineDoesNotOvershootCloseKeys) {
    // Two keys close together between two far ones: uniform Catmull-Rom would loop here.
    CameraPath p;
    p.keys = {key(0, {0, 0, 0}, {0, 0, -1}), key(1, {10, 0, 0}, {10, 0, -1}),
              key(2, {10.1, 0, 0}, {10.1, 0, -1}), key(3, {20, 0, 0}, {20, 0, -1})};
    PathEvaluator e(p);
    double lastX = 0.0;
    for (double t = 0.0; t <= 3.0; t += 0.001) {
        double x = e.at(t).eye.x;
        EXPECT_GE(x, lastX - 1e-9) << t; // monotonic along x: no loop, no backtracking
        lastX = x;
    }
}

TEST(CameraPath, EasingShapesTheSegmentAndKeepsItsEnds) {
    CameraPath p;
    p.keys = {key(0, {0, 0, 0}, {0, 0, -1}), key(1, {10, 0, 0}, {10, 0, -1})};
    p.keys[0].ease = Easing::EaseInOut;
    PathEvaluator e(p);
    EXPECT_LT(e.at(0.1).eye.x, 1.0); // slow start (linear would be 1)
    EXPECT_NEAR(e.at(0.5).eye.x, 5.0, 1e-9);
    EXPECT_GT(e.at(0.9).eye.x, 9.0); // slow stop
    p.keys[0].ease = Easing::Hold;
    PathEvaluator hold(p);
    EXPECT_EQ(hold.at(0.99).eye.x, 0.0);
    EXPECT_EQ(hold.at(1.0).eye.x, 10.0);
    for (Easing ez : {Easing::Linear, Easing::EaseIn, Easing::EaseOut, Easing::EaseInOut}) {
        double last = 0.0;
        for (double u = 0.0; u <= 1.0; u += 0.01) {
            EXPECT_GE(ease(ez, u), last);
            last = ease(ez, u);
        }
        EXPECT_EQ(ease(ez, 0.0), 0.0);
        EXPECT_EQ(ease(ez, 1.0), 1.0);
    }
}

TEST(CameraPath, StraightDownTargetIsWellDefined) {
    CameraPath p;
    p.keys = {key(0, {0, 10, 0}, {0, 0, 0}), key(1, {0, 10, -5}, {0, 0, -5}),
              key(2, {0, 10, -5}, {0, 10, -5})}; // target on the eye: keeps the last view
    PathEvaluator e(p);
    Smoothness s = sample(e, 0, 2);
    EXPECT_TRUE(s.finite);
    EXPECT_LT(angleBetween(e.at(0).forward(), {0, -1, 0}), 1e-7);
}

TEST(PathEvents, SettingsFollowPathTimeBothWays) {
    PathEvent off;
    off.t = 1.0;
    off.set = {{"ssr.enabled", "false"}};
    PathEvent on;
    on.t = 3.0;
    on.set = {{"ssr.enabled", "true"}, {"ssr.maxSteps", "16"}};
    PathEventPlayer player({on, off}); // sorted by time on construction
    Settings s;
    player.update(0.5, s);
    EXPECT_TRUE(s.options().ssr.enabled);
    player.update(1.0, s);
    EXPECT_FALSE(s.options().ssr.enabled);
    player.update(3.5, s);
    EXPECT_TRUE(s.options().ssr.enabled);
    EXPECT_EQ(s.options().ssr.maxSteps, 16);
    player.update(2.0, s); // scrubbed back: the later event is undone
    EXPECT_FALSE(s.options().ssr.enabled);
    EXPECT_EQ(s.options().ssr.maxSteps, 64);
    player.update(0.0, s); // a loop coming round
    EXPECT_TRUE(s.options().ssr.enabled);
}

TEST(PathEvents, HandChangesStayUntilTheNextEvent) {
    PathEvent off;
    off.t = 1.0;
    off.set = {{"ssr.enabled", "false"}};
    PathEventPlayer player({off});
    Settings s;
    player.update(2.0, s);
    EXPECT_FALSE(s.options().ssr.enabled);
    s.set("ssr.enabled", "true"); // the user presses F2
    player.update(2.5, s);
    EXPECT_TRUE(s.options().ssr.enabled);
    s.set("render.exposure", "2");
    player.update(0.0, s);
    EXPECT_TRUE(s.options().ssr.enabled);         // back to the value before playback
    EXPECT_EQ(s.options().render.exposure, 2.0f); // untouched by events
    player.restore(s);
}

TEST(PathEvents, EveryDottedSettingWorksInAnEvent) {
    // Each key of the table, set to a value other than its default, through an event.
    Settings defaults;
    for (const SettingSpec& spec : settingSpecs()) {
        std::string value;
        switch (spec.type) {
        case SettingType::Bool:
            value = (defaults.number(spec.key) != 0.0) ? "false" : "true";
            break;
        case SettingType::Choice:
            value = spec.choices[std::size_t(spec.defaultValue) == 0 ? 1 : 0];
            break;
        case SettingType::Int:
            value = spec.choices.empty()
                        ? std::to_string(
                              int(spec.defaultValue == spec.maximum ? spec.minimum : spec.maximum))
                        : spec.choices.back();
            break;
        case SettingType::Float:
            value = std::to_string(spec.defaultValue == spec.maximum ? spec.minimum : spec.maximum);
            break;
        }
        ASSERT_NO_THROW(checkEventAssignment(spec.key, value)) << spec.key;
        PathEvent e;
        e.t = 0.5;
        e.set = {{spec.key, value}};
        PathEventPlayer player({e});
        Settings s;
        player.update(1.0, s);
        EXPECT_NE(s.text(spec.key), defaults.text(spec.key)) << spec.key;
        player.update(0.0, s);
        EXPECT_EQ(s.text(spec.key), defaults.text(spec.key)) << spec.key;
    }
    EXPECT_THROW(checkEventAssignment("ssr.nonsense", "1"), SettingError);
    EXPECT_THROW(checkEventAssignment("ssr.enabled", "maybe"), SettingError);
}

TEST(PathPlayback, SpeedPauseAndEndOfAnOpenPath) {
    CameraPath p = sPath();
    p.speed = 2.0;
    PathPlayback play(p);
    play.advance(1.0);
    EXPECT_DOUBLE_EQ(play.time(), 2.0);
    play.setPlaying(false);
    play.advance(1.0);
    EXPECT_DOUBLE_EQ(play.time(), 2.0);
    play.setPlaying(true);
    EXPECT_FALSE(play.finished());
    play.advance(10.0);
    EXPECT_TRUE(play.finished());
    EXPECT_DOUBLE_EQ(play.time(), 6.0);
    EXPECT_THROW(PathPlayback(CameraPath{}), std::invalid_argument);
}

} // namespace
} // namespace cliphud::test
