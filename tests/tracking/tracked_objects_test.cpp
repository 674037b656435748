// The registry: the road scene's own tracks, node following through animation, a tracks file
// laid over them, and feed-style create / update / remove.

#include "app/exit_codes.h"
#include "app/tracking/scene_tracks.h"
#include "app/tracking/tracked_objects.h"
#include "app/tracking/tracking_sources.h"
#include "render/scene/animation.h"
#include "render/scene/road_scenes.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <fstream>

namespace cliphud {
namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, const char* what) {
    EXPECT_NEAR(a.x, b.x, 1e-4f) << what;
    EXPECT_NEAR(a.y, b.y, 1e-4f) << what;
    EXPECT_NEAR(a.z, b.z, 1e-4f) << what;
}

TEST(SceneTracks, RoadSceneDeclaresItsFiveObjects) {
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    std::vector<TrackedObject> objects = sceneTrackedObjects(scene);
    ASSERT_EQ(objects.size(), 5u);
    std::vector<std::string> ids, labels, kinds;
    for (const TrackedObject& o : objects) {
        ids.push_back(o.id);
        labels.push_back(o.label);
        kinds.push_back(o.kind);
        ASSERT_GE(o.node, 0);
        EXPECT_EQ(scene.nodes[std::size_t(o.node)].name, o.id);
    }
    EXPECT_EQ(ids, (std::vector<std::string>{"car red", "car blue", "van white", "hazard cone",
                                             "waypoint exit 4"}));
    EXPECT_EQ(labels,
              (std::vector<std::string>{"Car 12", "Oncoming 7", "Van 3", "Debris", "Exit 4"}));
    EXPECT_EQ(kinds,
              (std::vector<std::string>{"vehicle", "vehicle", "vehicle", "hazard", "waypoint"}));
    EXPECT_EQ(objects[3].priority, 3);
    // Meshes are framed by their world bounds; the waypoint has no mesh and is a point.
    expectNear(objects[0].position, {1.9f, 0.95f, -22.0f}, "car red centre");
    expectNear(objects[0].halfExtent, {0.9f, 0.65f, 2.2f}, "car red extent");
    expectNear(objects[3].position, {-1.6f, 0.35f, 24.0f}, "cone behind the start");
    expectNear(objects[3].halfExtent, {0.25f, 0.35f, 0.25f}, "cone extent");
    expectNear(objects[4].position, {1.9f, 0.0f, -320.0f}, "waypoint");
    expectNear(objects[4].halfExtent, glm::vec3(0.0f), "waypoint is a point");
}

TEST(SceneTracks, ARotatedScaledNodeIsFramedByItsTransformedBounds) {
    Scene scene;
    Mesh mesh;
    mesh.primitives.resize(2);
    mesh.primitives[0].bounds.add(glm::vec3(-1.0f, 0.0f, -2.0f));
    mesh.primitives[0].bounds.add(glm::vec3(1.0f, 1.0f, 2.0f));
    mesh.primitives[1].bounds.add(glm::vec3(0.0f, 1.0f, 0.0f));
    mesh.primitives[1].bounds.add(glm::vec3(0.5f, 3.0f, 1.0f));
    scene.meshes.push_back(mesh);
    Node node;
    node.mesh = 0;
    node.translation = glm::vec3(10.0f, -2.0f, 5.0f);
    node.rotation = glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f)));
    node.scale = glm::vec3(2.0f, 0.5f, 1.5f);
    node.track = TrackInfo{};
    scene.nodes.push_back(node);
    scene.updateWorldTransforms();
    Bounds local;
    local.add(mesh.primitives[0].bounds);
    local.add(mesh.primitives[1].bounds);
    Bounds world = local.transformed(scene.nodes[0].world);
    std::vector<TrackedObject> objects = sceneTrackedObjects(scene);
    ASSERT_EQ(objects.size(), 1u);
    expectNear(objects[0].position, world.centre(), "centre of the transformed box");
    expectNear(objects[0].halfExtent, (world.max - world.min) * 0.5f, "its half size");
}

TEST(SceneTracks, IdsStayUniqueForNamelessAndSharedNames) {
    Scene scene;
    scene.nodes.resize(4);
    scene.nodes[0].name = "truck";
    scene.nodes[1].name = "truck";
    scene.nodes[3].name = "solo";
    for (Node& n : scene.nodes) {
        n.track = TrackInfo{};
    }
    scene.nodes[1].translation = glm::vec3(5, 6, 7);
    scene.updateWorldTransforms();
    std::vector<TrackedObject> objects = sceneTrackedObjects(scene);
    ASSERT_EQ(objects.size(), 4u);
    EXPECT_EQ(objects[0].id, "truck (node 0)");
    EXPECT_EQ(objects[1].id, "truck (node 1)");
    EXPECT_EQ(objects[2].id, "node 2");
    EXPECT_EQ(objects[3].id, "solo");
    expectNear(objects[1].position, {5, 6, 7}, "a node without a mesh: its origin");
    std::string error;
    EXPECT_EQ(findNodeByName(scene, "solo", error), 3);
    EXPECT_EQ(findNodeByName(scene, "truck", error), -1);
    EXPECT_EQ(error, "2 nodes are named 'truck'");
    EXPECT_EQ(findNodeByName(scene, "bus", error), -1);
    EXPECT_EQ(error, "no node named 'bus' in the scene");
}

TEST(TrackedObjects, NodeFollowersMoveWithTheAnimation) {
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    TrackedObjects registry;
    EXPECT_TRUE(registry.reset(scene, {}).empty());
    expectNear(registry.find("car red")->position, {1.9f, 0.95f, -22.0f}, "t=0");
    animateScene(scene, 10.0f); // halfway along the 20 s drive from z=-22 to z=-262
    registry.frame(scene);
    expectNear(registry.find("car red")->position, {1.9f, 0.95f, -142.0f}, "t=10");
    expectNear(registry.find("car blue")->position, {-1.9f, 0.95f, -50.0f}, "t=10 oncoming");
    expectNear(registry.find("hazard cone")->position, {-1.6f, 0.35f, 24.0f}, "cone stays");
}

TEST(TrackedObjects, FileEntriesOverrideTheSceneAndAddObjects) {
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    TrackedObjects registry;
    TrackFileEntry relabel{{}, "t.json: objects[0]"};
    relabel.update.id = "car red";
    relabel.update.label = "Car 12 (file)";
    relabel.update.priority = 9;
    TrackFileEntry fresh{{}, "t.json: objects[1]"};
    fresh.update.id = "exit 5";
    fresh.update.position = glm::vec3(0, 0, -500);
    fresh.update.kind = "waypoint";
    TrackFileEntry boxed{{}, "t.json: objects[2]"};
    boxed.update.id = "van box";
    boxed.update.node = "van white";
    boxed.update.halfExtent = glm::vec3(3.0f);
    TrackFileEntry unknown{{}, "t.json: objects[3]"};
    unknown.update.id = "ghost";
    unknown.update.node = "no such node";
    std::vector<std::string> errors = registry.reset(scene, {relabel, fresh, boxed, unknown});
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], "t.json: objects[3].node: no node named 'no such node' in the scene");
    EXPECT_EQ(registry.objects().size(), 7u);
    const TrackedObject* car = registry.find("car red");
    ASSERT_TRUE(car);
    EXPECT_EQ(car->label, "Car 12 (file)");
    EXPECT_EQ(car->priority, 9);
    EXPECT_EQ(car->kind, "vehicle"); // not given: the scene's stays
    EXPECT_GE(car->node, 0);         // still follows its node
    const TrackedObject* exit5 = registry.find("exit 5");
    ASSERT_TRUE(exit5);
    EXPECT_EQ(exit5->label, "exit 5"); // no label: the id
    EXPECT_EQ(exit5->node, -1);
    const TrackedObject* van = registry.find("van box");
    ASSERT_TRUE(van);
    animateScene(scene, 20.0f, false);
    registry.frame(scene);
    expectNear(van->position, {1.9f, 0.95f, -115.0f}, "follows the van");
    expectNear(van->halfExtent, glm::vec3(3.0f), "its own extent, not the mesh's");
    EXPECT_FALSE(registry.find("ghost"));
}

TEST(TrackedObjects, FeedCreatesUpdatesFreesAndRemoves) {
    Scene scene = wetRoadScene();
    animateScene(scene, 0.0f);
    TrackedObjects registry;
    registry.reset(scene, {});
    TrackUpdate u;
    u.id = "car7";
    u.label = "Car 7";
    EXPECT_EQ(registry.apply(scene, u), "position: a new object needs a position or a node");
    EXPECT_FALSE(registry.find("car7"));
    u.position = glm::vec3(1, 2, 3);
    EXPECT_EQ(registry.apply(scene, u), "");
    ASSERT_TRUE(registry.find("car7"));
    EXPECT_EQ(registry.find("car7")->label, "Car 7");
    TrackUpdate move;
    move.id = "car7";
    move.position = glm::vec3(4, 5, 6);
    EXPECT_EQ(registry.apply(scene, move), "");
    EXPECT_EQ(registry.find("car7")->position, glm::vec3(4, 5, 6));
    EXPECT_EQ(registry.find("car7")->label, "Car 7"); // partial update keeps the rest

    // A position frees a scene object from its node: the animation no longer moves it.
    TrackUpdate pin;
    pin.id = "car red";
    pin.position = glm::vec3(0, 0, -10);
    EXPECT_EQ(registry.apply(scene, pin), "");
    animateScene(scene, 5.0f);
    registry.frame(scene);
    EXPECT_EQ(registry.find("car red")->node, -1);
    EXPECT_EQ(registry.find("car red")->position, glm::vec3(0, 0, -10));

    TrackUpdate badNode;
    badNode.id = "car7";
    badNode.node = "nowhere";
    EXPECT_EQ(registry.apply(scene, badNode), "node: no node named 'nowhere' in the scene");

    std::size_t before = registry.objects().size();
    TrackUpdate removeFirst;
    removeFirst.id = registry.objects().front().id;
    removeFirst.remove = true;
    EXPECT_EQ(registry.apply(scene, removeFirst), "");
    EXPECT_EQ(registry.objects().size(), before - 1);
    EXPECT_FALSE(registry.find(removeFirst.id));
    // Every other object is still found by its id after the removal reordered the list.
    for (const TrackedObject& o : registry.objects()) {
        ASSERT_TRUE(registry.find(o.id));
        EXPECT_EQ(registry.find(o.id), &o);
    }
    EXPECT_EQ(registry.apply(scene, removeFirst), ""); // again: nothing to do, not an error
    EXPECT_EQ(registry.objects().size(), before - 1);
}

TEST(TrackingSources, UnknownNodeInTheTracksFileIsBadInputNamingIt) {
    std::string dir = test::freshDir("tracking_sources");
    std::ofstream(dir + "/t.json") << R"({"objects": [{"id": "x", "node": "truck 9"}]})";
    Scene scene = wetRoadScene();
    try {
        TrackingSources sources(scene, dir + "/t.json", std::nullopt);
        FAIL() << "no error";
    } catch (const BadInputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  dir + "/t.json: objects[0].node: no node named 'truck 9' in the scene");
    }
}

} // namespace
} // namespace cliphud
