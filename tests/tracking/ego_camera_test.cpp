// --camera ego: the registry keeps the host vehicle an OSI message marks, and the camera sits
// at its driver's eye looking along its forward, following its yaw, pitch and roll.

#include "app/tracking/osi/osi_message.h"
#include "app/tracking/tracked_objects.h"
#include "app/viewer/ego_camera.h"
#include "app/tracking/osi/proto/osi3_subset.pb.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace cliphud {
namespace {

std::string hostMessage(double x, double yaw, double pitch) {
    osi3::GroundTruth gt;
    gt.mutable_host_vehicle_id()->set_value(1);
    for (std::uint64_t id : {1, 2}) {
        auto* m = gt.add_moving_object();
        m->mutable_id()->set_value(id);
        auto* base = m->mutable_base();
        base->mutable_position()->set_x(id == 1 ? x : x + 30);
        base->mutable_position()->set_z(0.75);
        base->mutable_dimension()->set_length(4.5);
        base->mutable_dimension()->set_width(1.8);
        base->mutable_dimension()->set_height(1.5);
        base->mutable_orientation()->set_yaw(yaw);
        base->mutable_orientation()->set_pitch(pitch);
    }
    return gt.SerializeAsString();
}

void expectVec(const glm::vec3& got, const glm::vec3& want, float tol = 1e-4f) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

TEST(EgoCamera, RegistryKeepsTheHostVehicle) {
    Scene scene;
    TrackedObjects registry;
    registry.reset(scene, {});
    EXPECT_EQ(registry.ego(), nullptr);
    std::vector<TrackUpdate> updates;
    ASSERT_EQ(decodeOsiMessage(hostMessage(10, M_PI / 2, 0), {}, updates), "");
    for (const TrackUpdate& u : updates) {
        ASSERT_EQ(registry.apply(scene, u), "");
    }
    const TrackedObject* ego = registry.ego();
    ASSERT_NE(ego, nullptr);
    EXPECT_EQ(ego->id, "osi:1");
    expectVec(ego->orientation * glm::vec3(0, 0, -1), {-1, 0, 0});
    TrackUpdate gone;
    gone.id = "osi:1";
    gone.remove = true;
    registry.apply(scene, gone);
    EXPECT_EQ(registry.ego(), nullptr);
}

TEST(EgoCamera, DriverEyeLooksAlongTheVehicle) {
    std::vector<TrackUpdate> updates;
    ASSERT_EQ(decodeOsiMessage(hostMessage(10, M_PI / 2, 0), {}, updates), "");
    TrackedObject ego;
    ego.position = *updates[0].position;
    ego.halfExtent = *updates[0].halfExtent;
    ego.orientation = *updates[0].orientation;
    Camera lens;
    lens.fovY = 1.0f;
    const Camera c = egoCamera(ego, lens);
    // OSI (10, 0, 0.75) is the scene's (0, 0.75, -10); the box bottom is at 0, the eye 1.2 up.
    expectVec(c.eye, {0, kEgoEyeHeight, -10});
    // Yaw 90 degrees: facing OSI's +y, the scene's -X.
    expectVec(glm::normalize(c.target - c.eye), {-1, 0, 0});
    expectVec(c.up, {0, 1, 0});
    EXPECT_EQ(c.fovY, 1.0f);
    EXPECT_FALSE(c.orthographic);
}

TEST(EgoCamera, PitchAndRollTurnTheView) {
    // OSI pitch is about the vehicle's left axis: positive pitch puts the nose down.
    std::vector<TrackUpdate> updates;
    ASSERT_EQ(decodeOsiMessage(hostMessage(0, 0, 0.1), {}, updates), "");
    TrackedObject ego;
    ego.position = *updates[0].position;
    ego.halfExtent = *updates[0].halfExtent;
    ego.orientation = *updates[0].orientation;
    const Camera c = egoCamera(ego, Camera{});
    const glm::vec3 forward = glm::normalize(c.target - c.eye);
    expectVec(forward, {0, -std::sin(0.1f), -std::cos(0.1f)});
    expectVec(c.up, {0, std::cos(0.1f), -std::sin(0.1f)});
    // Without a size, the eye is 1.2 m above the object's point.
    ego.halfExtent = glm::vec3(0.0f);
    ego.orientation = glm::quat(1, 0, 0, 0);
    expectVec(egoCamera(ego, Camera{}).eye, ego.position + glm::vec3(0, kEgoEyeHeight, 0));
}

} // namespace
} // namespace cliphud
