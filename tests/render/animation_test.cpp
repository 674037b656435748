// Node animation playback: sampler values at and between keys against hand-computed ones, the
// short way round for quaternions, clamping outside the keys, loop wrap, and world matrices of
// children following an animated parent.

#include "render/scene/animation.h"
#include "render/scene/gltf_import.h"
#include "tests/support/gltf_samples.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <limits>

namespace cliphud::test {
namespace {

constexpr float kEps = 1e-5f;

AnimationSampler sampler(std::vector<float> times, std::vector<glm::vec4> values,
                         Interpolation interpolation = Interpolation::Linear) {
    AnimationSampler s;
    s.times = std::move(times);
    s.values = std::move(values);
    s.interpolation = interpolation;
    return s;
}

glm::vec4 asVec4(const glm::quat& q) {
    return {q.x, q.y, q.z, q.w};
}

glm::vec4 axisAngle(float degrees, const glm::vec3& axis) {
    return asVec4(glm::angleAxis(glm::radians(degrees), axis));
}

void expectNear(const glm::vec4& actual, const glm::vec4& expected, float eps = kEps) {
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(actual[i], expected[i], eps) << "component " << i;
    }
}

// Quaternions q and -q are the same rotation.
void expectSameRotation(const glm::vec4& actual, const glm::vec4& expected) {
    EXPECT_NEAR(std::fabs(glm::dot(actual, expected)), 1.0f, kEps)
        << actual.x << " " << actual.y << " " << actual.z << " " << actual.w;
}

TEST(Animation, LinearTranslationAtAndBetweenKeys) {
    AnimationSampler s = sampler({1.0f, 3.0f}, {{0, 0, 0, 0}, {4, 2, 0, 0}});
    expectNear(sampleAnimation(s, AnimationPath::Translation, 1.0f), {0, 0, 0, 0});
    expectNear(sampleAnimation(s, AnimationPath::Translation, 3.0f), {4, 2, 0, 0});
    expectNear(sampleAnimation(s, AnimationPath::Translation, 2.0f), {2, 1, 0, 0});
    expectNear(sampleAnimation(s, AnimationPath::Translation, 1.5f), {1, 0.5f, 0, 0});
}

TEST(Animation, StepHoldsEachKeyUntilTheNext) {
    AnimationSampler s = sampler({0.0f, 1.0f, 2.0f}, {{1, 1, 1, 0}, {2, 2, 2, 0}, {3, 3, 3, 0}},
                                 Interpolation::Step);
    expectNear(sampleAnimation(s, AnimationPath::Scale, 0.0f), {1, 1, 1, 0});
    expectNear(sampleAnimation(s, AnimationPath::Scale, 0.99f), {1, 1, 1, 0});
    expectNear(sampleAnimation(s, AnimationPath::Scale, 1.0f), {2, 2, 2, 0});
    expectNear(sampleAnimation(s, AnimationPath::Scale, 1.7f), {2, 2, 2, 0});
    expectNear(sampleAnimation(s, AnimationPath::Scale, 2.0f), {3, 3, 3, 0});
}

TEST(Animation, CubicSplineFollowsTheHermiteWithTangentsScaledByTheInterval) {
    // Keys at 0 s and 2 s: value 0 leaving with tangent 1, value 1 arriving with tangent 0.
    // The first in-tangent and the last out-tangent never matter: they are 9 to prove it.
    AnimationSampler s = sampler(
        {0.0f, 2.0f},
        {{9, 9, 9, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {9, 9, 9, 0}},
        Interpolation::CubicSpline);
    // p(u) = h00 p0 + h10 (dt m0) + h01 p1 + h11 (dt m1), dt = 2, p0 = 0, m0 = 1, p1 = 1, m1 = 0
    // u = 0.25: h10 = 0.140625, h01 = 0.15625  ->  0.140625 * 2 + 0.15625 = 0.4375
    // u = 0.5:  h10 = 0.125,    h01 = 0.5      ->  0.125 * 2 + 0.5 = 0.75
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 0.0f).x, 0.0f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 0.5f).x, 0.4375f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 1.0f).x, 0.75f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 2.0f).x, 1.0f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 1.0f).y, 0.0f, kEps);
}

TEST(Animation, CubicSplineRotationIsNormalised) {
    glm::vec4 zero(0.0f);
    AnimationSampler s = sampler(
        {0.0f, 1.0f}, {zero, axisAngle(0, {0, 0, 1}), zero, zero, axisAngle(90, {0, 0, 1}), zero},
        Interpolation::CubicSpline);
    glm::vec4 mid = sampleAnimation(s, AnimationPath::Rotation, 0.5f);
    EXPECT_NEAR(glm::length(mid), 1.0f, kEps);
    // With zero tangents the midpoint is the chord's middle, which normalises to 45 degrees.
    expectSameRotation(mid, axisAngle(45, {0, 0, 1}));
}

TEST(Animation, LinearRotationIsASlerp) {
    AnimationSampler s = sampler({0.0f, 1.0f}, {axisAngle(0, {0, 1, 0}), axisAngle(90, {0, 1, 0})});
    glm::vec4 q = sampleAnimation(s, AnimationPath::Rotation, 0.25f);
    EXPECT_NEAR(glm::length(q), 1.0f, kEps);
    // A slerp turns at constant speed: a quarter of the way is 22.5 degrees (a normalised lerp
    // would give about 20.1).
    expectSameRotation(q, axisAngle(22.5f, {0, 1, 0}));
}

TEST(Animation, AntipodalQuaternionsTakeTheShortWay) {
    // -q is the same 90-degree turn as q; interpolating towards it literally would swing
    // through 270 degrees, the short way is 45 at the middle.
    AnimationSampler s =
        sampler({0.0f, 1.0f}, {axisAngle(0, {0, 1, 0}), -axisAngle(90, {0, 1, 0})});
    glm::vec4 q = sampleAnimation(s, AnimationPath::Rotation, 0.5f);
    expectSameRotation(q, axisAngle(45, {0, 1, 0}));
    glm::vec3 x = glm::quat(q.w, q.x, q.y, q.z) * glm::vec3(1, 0, 0);
    EXPECT_NEAR(x.x, std::sqrt(0.5f), kEps);
    EXPECT_NEAR(x.z, -std::sqrt(0.5f), kEps);
}

TEST(Animation, NearlyEqualRotationsStayFinite) {
    AnimationSampler s =
        sampler({0.0f, 1.0f}, {axisAngle(10, {1, 0, 0}), axisAngle(10.001f, {1, 0, 0})});
    glm::vec4 q = sampleAnimation(s, AnimationPath::Rotation, 0.5f);
    EXPECT_NEAR(glm::length(q), 1.0f, kEps);
    expectSameRotation(q, axisAngle(10.0005f, {1, 0, 0}));
}

TEST(Animation, ClampsBeforeTheFirstAndAfterTheLastKey) {
    AnimationSampler s = sampler({1.0f, 2.0f}, {{5, 0, 0, 0}, {7, 0, 0, 0}});
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 0.0f).x, 5.0f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, -3.0f).x, 5.0f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 2.5f).x, 7.0f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 1e9f).x, 7.0f, kEps);
    float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, nan).x, 5.0f, kEps);
}

TEST(Animation, CubicSplineClampsToKeyValuesNotTangents) {
    AnimationSampler s = sampler(
        {0.0f, 1.0f},
        {{9, 0, 0, 0}, {1, 0, 0, 0}, {9, 0, 0, 0}, {9, 0, 0, 0}, {2, 0, 0, 0}, {9, 0, 0, 0}},
        Interpolation::CubicSpline);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, -1.0f).x, 1.0f, kEps);
    EXPECT_NEAR(sampleAnimation(s, AnimationPath::Translation, 3.0f).x, 2.0f, kEps);
}

// One root "car" and its child "driver" 1 up; the car's translation and rotation animated.
Scene carScene() {
    Scene scene;
    Node car;
    car.name = "car";
    Node driver;
    driver.name = "driver";
    driver.parent = 0;
    driver.translation = {0, 1, 0};
    scene.nodes = {car, driver};
    Animation a;
    a.samplers.push_back(sampler({0.0f, 2.0f}, {{0, 0, 0, 0}, {2, 0, 0, 0}}));
    a.samplers.push_back(
        sampler({0.0f, 2.0f}, {axisAngle(0, {0, 0, 1}), axisAngle(90, {0, 0, 1})}));
    a.channels.push_back({0, 0, AnimationPath::Translation});
    a.channels.push_back({1, 0, AnimationPath::Rotation});
    a.duration = 2.0f;
    scene.animations.push_back(a);
    scene.updateWorldTransforms();
    return scene;
}

TEST(Animation, LoopWrapsAroundTheDuration) {
    Scene scene = carScene();
    animateScene(scene, 3.0f, true); // 3 s into a 2 s loop is 1 s
    EXPECT_NEAR(scene.nodes[0].translation.x, 1.0f, kEps);
    animateScene(scene, 5.5f, true); // 1.5 s
    EXPECT_NEAR(scene.nodes[0].translation.x, 1.5f, kEps);
    animateScene(scene, -0.5f, true); // also 1.5 s
    EXPECT_NEAR(scene.nodes[0].translation.x, 1.5f, kEps);
    animateScene(scene, 3.0f, false); // without the loop it holds the last key
    EXPECT_NEAR(scene.nodes[0].translation.x, 2.0f, kEps);
}

TEST(Animation, ChildWorldMatrixFollowsTheAnimatedParent) {
    Scene scene = carScene();
    animateScene(scene, 1.0f, false); // car at x = 1, turned 45 degrees about Z
    glm::vec3 carAt = glm::vec3(scene.nodes[0].world[3]);
    glm::vec3 driverAt = glm::vec3(scene.nodes[1].world[3]);
    EXPECT_NEAR(carAt.x, 1.0f, kEps);
    // The driver's (0, 1, 0) offset turned 45 degrees about Z, from the car's position.
    float h = std::sqrt(0.5f);
    EXPECT_NEAR(driverAt.x, 1.0f - h, kEps);
    EXPECT_NEAR(driverAt.y, h, kEps);
    EXPECT_NEAR(driverAt.z, 0.0f, kEps);
    EXPECT_EQ(scene.nodes[1].translation, glm::vec3(0, 1, 0)); // its own TRS is untouched
}

TEST(Animation, NodeWithAMatrixIsNotAnimated) {
    Scene scene = carScene();
    scene.nodes[0].hasMatrix = true;
    scene.nodes[0].local = glm::mat4(1.0f);
    scene.nodes[0].local[3] = glm::vec4(7, 0, 0, 1);
    animateScene(scene, 1.0f, false);
    EXPECT_EQ(scene.nodes[0].translation, glm::vec3(0.0f));
    EXPECT_EQ(glm::vec3(scene.nodes[0].world[3]), glm::vec3(7, 0, 0));
}

TEST(Animation, EveryAnimationPlaysOnItsOwnLoop) {
    Scene scene = carScene();
    Animation lift;
    lift.samplers.push_back(sampler({0.0f, 1.0f}, {{1, 1, 1, 0}, {3, 3, 3, 0}}));
    lift.channels.push_back({0, 1, AnimationPath::Scale});
    lift.duration = 1.0f;
    scene.animations.push_back(lift);
    animateScene(scene, 1.5f, true); // car: 1.5 of 2 s; lift: 0.5 of 1 s
    EXPECT_NEAR(scene.nodes[0].translation.x, 1.5f, kEps);
    EXPECT_NEAR(scene.nodes[1].scale.y, 2.0f, kEps);
}

TEST(Animation, ImportedAnimationMovesItsNode) {
    GltfBuilder b;
    int in = b.addFloats({0.0f, 1.0f}, "SCALAR");
    int out = b.addFloats({0, 0, 0, 0, 0, -10}, "VEC3");
    b.add("nodes", {{"name", "car"}});
    b.addRootNode({{"name", "road"}, {"translation", {100, 0, 0}}, {"children", {0}}});
    b.add("animations",
          {{"samplers", {{{"input", in}, {"output", out}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
    std::string text = b.gltf().dump();
    GltfSource src;
    src.displayName = "drive.gltf";
    src.bytes.assign(text.begin(), text.end());
    Scene scene = importGltf(src);
    animateScene(scene, 0.25f);
    ASSERT_EQ(scene.nodes[1].name, "car");
    glm::vec3 at = glm::vec3(scene.nodes[1].world[3]);
    EXPECT_NEAR(at.x, 100.0f, kEps);
    EXPECT_NEAR(at.z, -2.5f, kEps);
}

} // namespace
} // namespace cliphud::test
