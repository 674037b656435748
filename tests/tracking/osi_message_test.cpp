// OSI GroundTruth and SensorView messages built with the generated classes of our subset,
// serialised, decoded: positions, orientations, extents, velocities, time and the ego checked
// numerically through the default axis mapping and an overridden one; the GroundTruth /
// SensorView detection; and the refusals (bad bytes, objects without id, limits).

#include "app/tracking/osi/osi_message.h"
#include "app/tracking/osi/osi_wire.h"
#include "app/tracking/osi/proto/osi3_subset.pb.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace cliphud {
namespace {

void setMoving(osi3::MovingObject& m, std::uint64_t id, glm::dvec3 p, glm::dvec3 lwh,
               glm::dvec3 rpy, glm::dvec3 v) {
    m.mutable_id()->set_value(id);
    auto* base = m.mutable_base();
    base->mutable_position()->set_x(p.x);
    base->mutable_position()->set_y(p.y);
    base->mutable_position()->set_z(p.z);
    base->mutable_dimension()->set_length(lwh.x);
    base->mutable_dimension()->set_width(lwh.y);
    base->mutable_dimension()->set_height(lwh.z);
    base->mutable_orientation()->set_roll(rpy.x);
    base->mutable_orientation()->set_pitch(rpy.y);
    base->mutable_orientation()->set_yaw(rpy.z);
    base->mutable_velocity()->set_x(v.x);
    base->mutable_velocity()->set_y(v.y);
    base->mutable_velocity()->set_z(v.z);
}

osi3::GroundTruth sampleGroundTruth() {
    osi3::GroundTruth gt;
    gt.mutable_version()->set_version_major(3);
    gt.mutable_version()->set_version_minor(8);
    gt.mutable_timestamp()->set_seconds(12);
    gt.mutable_timestamp()->set_nanos(250000000);
    gt.mutable_host_vehicle_id()->set_value(1);
    auto* ego = gt.add_moving_object();
    setMoving(*ego, 1, {10, 2, 0.75}, {4.5, 1.8, 1.5}, {0, 0, 0}, {20, 0, 0});
    ego->set_type(osi3::MovingObject::TYPE_VEHICLE);
    ego->mutable_vehicle_classification()->set_type(
        osi3::MovingObject::VehicleClassification::TYPE_MEDIUM_CAR);
    auto* truck = gt.add_moving_object();
    // 30 m ahead, 3.5 m to the left, turned 90 degrees left, moving left at 5 m/s.
    setMoving(*truck, 7, {40, 3.5, 1.8}, {12, 2.5, 3.6}, {0, 0, M_PI / 2}, {0, 5, 0});
    truck->set_type(osi3::MovingObject::TYPE_VEHICLE);
    truck->mutable_vehicle_classification()->set_type(
        osi3::MovingObject::VehicleClassification::TYPE_HEAVY_TRUCK);
    auto* walker = gt.add_moving_object();
    setMoving(*walker, 9, {15, -4, 0.9}, {0.4, 0.6, 1.8}, {0, 0, 0}, {0, 0, 0});
    walker->set_type(osi3::MovingObject::TYPE_PEDESTRIAN);
    auto* pole = gt.add_stationary_object();
    pole->mutable_id()->set_value(40);
    pole->mutable_base()->mutable_position()->set_x(25);
    pole->mutable_base()->mutable_position()->set_y(-6);
    pole->mutable_base()->mutable_position()->set_z(3);
    pole->mutable_base()->mutable_dimension()->set_length(0.2);
    pole->mutable_base()->mutable_dimension()->set_width(0.2);
    pole->mutable_base()->mutable_dimension()->set_height(6);
    pole->mutable_classification()->set_type(osi3::StationaryObject::Classification::TYPE_POLE);
    return gt;
}

const TrackUpdate* byId(const std::vector<TrackUpdate>& updates, const std::string& id) {
    for (const TrackUpdate& u : updates) {
        if (u.id == id) {
            return &u;
        }
    }
    return nullptr;
}

void expectVec(const glm::vec3& got, const glm::vec3& want, float tol = 1e-5f) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

TEST(OsiMessage, GroundTruthObjectsLandOnSceneAxes) {
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decodeOsiMessage(sampleGroundTruth().SerializeAsString(), {}, out), "");
    ASSERT_EQ(out.size(), 4u);

    const TrackUpdate* ego = byId(out, "osi:1");
    ASSERT_TRUE(ego);
    EXPECT_TRUE(ego->ego);
    // OSI (10, 2, 0.75): x forward -> -Z, y left -> -X, z up -> +Y.
    expectVec(*ego->position, {-2, 0.75f, -10});
    expectVec(*ego->halfExtent, {0.9f, 0.75f, 2.25f}); // width, height, length
    expectVec(*ego->velocity, {0, 0, -20});
    ASSERT_TRUE(ego->time);
    EXPECT_DOUBLE_EQ(*ego->time, 12.25);
    EXPECT_EQ(*ego->kind, "vehicle");
    EXPECT_EQ(*ego->label, "car 1");
    // Zero angles: the car faces OSI's x, which is the scene's -Z, an own-axes identity.
    expectVec(*ego->orientation * glm::vec3(0, 0, -1), {0, 0, -1});

    const TrackUpdate* truck = byId(out, "osi:7");
    ASSERT_TRUE(truck);
    EXPECT_FALSE(truck->ego);
    expectVec(*truck->position, {-3.5f, 1.8f, -40});
    // Yaw 90 degrees: forward is OSI's +y (left), the scene's -X; up stays up.
    expectVec(*truck->orientation * glm::vec3(0, 0, -1), {-1, 0, 0});
    expectVec(*truck->orientation * glm::vec3(0, 1, 0), {0, 1, 0});
    expectVec(*truck->velocity, {-5, 0, 0});
    expectVec(*truck->halfExtent, {1.25f, 1.8f, 6});
    EXPECT_EQ(*truck->label, "truck 7");

    const TrackUpdate* walker = byId(out, "osi:9");
    ASSERT_TRUE(walker);
    EXPECT_EQ(*walker->kind, "pedestrian");
    EXPECT_EQ(*walker->label, "pedestrian 9");

    const TrackUpdate* pole = byId(out, "osi:40");
    ASSERT_TRUE(pole);
    EXPECT_EQ(*pole->kind, "stationary");
    EXPECT_EQ(*pole->label, "pole 40");
    expectVec(*pole->position, {6, 3, -25});
    expectVec(*pole->halfExtent, {0.1f, 3, 0.1f});
    EXPECT_FALSE(pole->velocity);
    EXPECT_DOUBLE_EQ(*pole->time, 12.25);
}

// Yaw, then pitch about the turned y, then roll about the turned x: checked against the
// rotation matrix Rz * Ry * Rx built by hand from OSI's definition.
TEST(OsiMessage, YawPitchRollComposeAsOsiSays) {
    const double roll = 0.3, pitch = -0.2, yaw = 1.1;
    osi3::GroundTruth gt;
    setMoving(*gt.add_moving_object(), 3, {0, 0, 0}, {4, 2, 1}, {roll, pitch, yaw}, {0, 0, 0});
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decodeOsiMessage(gt.SerializeAsString(), {}, out), "");
    ASSERT_EQ(out.size(), 1u);
    const glm::dmat3 rz(glm::dvec3(std::cos(yaw), std::sin(yaw), 0),
                        glm::dvec3(-std::sin(yaw), std::cos(yaw), 0), glm::dvec3(0, 0, 1));
    const glm::dmat3 ry(glm::dvec3(std::cos(pitch), 0, -std::sin(pitch)), glm::dvec3(0, 1, 0),
                        glm::dvec3(std::sin(pitch), 0, std::cos(pitch)));
    const glm::dmat3 rx(glm::dvec3(1, 0, 0), glm::dvec3(0, std::cos(roll), std::sin(roll)),
                        glm::dvec3(0, -std::sin(roll), std::cos(roll)));
    const glm::dmat3 r = rz * ry * rx;
    const glm::mat3 toScene = OsiOptions{}.toScene;
    // The object's forward, left and up in OSI, mapped: own -Z, -X and +Y in the scene.
    const glm::quat q = *out[0].orientation;
    expectVec(q * glm::vec3(0, 0, -1), toScene * glm::vec3(r[0]));
    expectVec(q * glm::vec3(-1, 0, 0), toScene * glm::vec3(r[1]));
    expectVec(q * glm::vec3(0, 1, 0), toScene * glm::vec3(r[2]));
}

TEST(OsiMessage, AxesOverridePerFeed) {
    OsiOptions options;
    ASSERT_EQ(setOsiOption(options, "axes", "+x-z+y"), "");
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decodeOsiMessage(sampleGroundTruth().SerializeAsString(), options, out), "");
    const TrackUpdate* truck = byId(out, "osi:7");
    ASSERT_TRUE(truck);
    // OSI (40, 3.5, 1.8) with x -> +X, y -> -Z, z -> +Y.
    expectVec(*truck->position, {40, 1.8f, -3.5f});
    // Yaw 90: forward is OSI's +y, now the scene's -Z.
    expectVec(*truck->orientation * glm::vec3(0, 0, -1), {0, 0, -1});
    expectVec(*truck->velocity, {0, 0, -5});
    // Extents stay on the object's own axes whatever the mapping.
    expectVec(*truck->halfExtent, {1.25f, 1.8f, 6});
    EXPECT_EQ(osiAxesText(options.toScene), "+x-z+y");
    EXPECT_EQ(osiAxesText(OsiOptions{}.toScene), "-z-x+y");
}

TEST(OsiMessage, AxesRefuseMirrorsAndRepeats) {
    OsiOptions options;
    EXPECT_NE(setOsiOption(options, "axes", "-z+x+y"), ""); // a mirror
    EXPECT_NE(setOsiOption(options, "axes", "+x+x+y"), "");
    EXPECT_NE(setOsiOption(options, "axes", "+x+y"), "");
    EXPECT_NE(setOsiOption(options, "axes", "+x+y+zz"), "");
    EXPECT_NE(setOsiOption(options, "axes", "up"), "");
    EXPECT_NE(setOsiOption(options, "colour", "red"), "");
    EXPECT_EQ(osiAxesText(options.toScene), "-z-x+y"); // unchanged by the refusals
}

TEST(OsiMessage, SensorViewGroundTruthIsRead) {
    osi3::SensorView sv;
    sv.mutable_timestamp()->set_seconds(100);
    sv.mutable_timestamp()->set_nanos(5);
    sv.mutable_sensor_id()->set_value(77);
    sv.mutable_host_vehicle_id()->set_value(7);
    *sv.mutable_global_ground_truth() = sampleGroundTruth();
    sv.mutable_global_ground_truth()->clear_host_vehicle_id();
    for (auto message : {OsiOptions::Message::Auto, OsiOptions::Message::SensorView}) {
        OsiOptions options;
        options.message = message;
        std::vector<TrackUpdate> out;
        ASSERT_EQ(decodeOsiMessage(sv.SerializeAsString(), options, out), "");
        ASSERT_EQ(out.size(), 4u);
        EXPECT_TRUE(byId(out, "osi:7")->ego);
        EXPECT_FALSE(byId(out, "osi:1")->ego);
        EXPECT_DOUBLE_EQ(*out[0].time, 100.000000005); // the SensorView's own timestamp
        expectVec(*byId(out, "osi:7")->position, {-3.5f, 1.8f, -40});
    }
}

// A GroundTruth whose field 7 is a traffic light (which has no place in our subset: written
// here by hand on the wire) must not be taken for a SensorView's field 7.
TEST(OsiMessage, TrafficLightsDoNotMakeASensorView) {
    osi3::GroundTruth gt;
    gt.mutable_timestamp()->set_seconds(3);
    std::string bytes = gt.SerializeAsString();
    // TrafficLight{id{value 5}, base{dimension{length 0.3}, position{x 1}}}.
    osi3::Identifier id;
    id.set_value(5);
    osi3::BaseStationary base;
    base.mutable_dimension()->set_length(0.3);
    base.mutable_position()->set_x(1);
    std::string light = "\x0a" + std::string(1, char(id.ByteSizeLong())) + id.SerializeAsString() +
                        "\x12" + std::string(1, char(base.ByteSizeLong())) +
                        base.SerializeAsString();
    bytes += "\x3a" + std::string(1, char(light.size())) + light;
    // And one moving object after it.
    osi3::GroundTruth objects;
    setMoving(*objects.add_moving_object(), 2, {5, 0, 0}, {4, 2, 1}, {0, 0, 0}, {0, 0, 0});
    bytes += objects.SerializeAsString();
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decodeOsiMessage(bytes, {}, out), "");
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, "osi:2");
    EXPECT_DOUBLE_EQ(*out[0].time, 3.0);
}

TEST(OsiMessage, ForcedMessageTypeWins) {
    osi3::SensorView sv;
    *sv.mutable_global_ground_truth() = sampleGroundTruth();
    OsiOptions options;
    options.message = OsiOptions::Message::GroundTruth;
    std::vector<TrackUpdate> out;
    // Read as a GroundTruth, a SensorView has no moving objects at fields 4/5.
    EXPECT_EQ(decodeOsiMessage(sv.SerializeAsString(), options, out), "");
    EXPECT_TRUE(out.empty());
}

TEST(OsiMessage, MalformedMessagesGiveOneLine) {
    std::vector<TrackUpdate> out;
    for (std::string bad : {std::string("{\"id\": \"car\"}"), std::string("\x2a\x05\x0a", 3),
                            std::string("\x00\x01", 2), std::string("\xff\xff\xff", 3)}) {
        std::string e = decodeOsiMessage(bad, {}, out);
        EXPECT_EQ(e.rfind("OSI: not a GroundTruth or SensorView: ", 0), 0u) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos);
    }
    EXPECT_TRUE(out.empty());
    // An empty message is a valid, empty GroundTruth.
    EXPECT_EQ(decodeOsiMessage("", {}, out), "");
    EXPECT_TRUE(out.empty());
}

TEST(OsiMessage, ObjectsNeedIdAndPositionAndSaneNumbers) {
    std::vector<TrackUpdate> out;
    osi3::GroundTruth gt = sampleGroundTruth();
    gt.mutable_moving_object(1)->clear_id();
    EXPECT_EQ(decodeOsiMessage(gt.SerializeAsString(), {}, out), "OSI: moving_object[1]: no id");
    gt = sampleGroundTruth();
    gt.mutable_stationary_object(0)->mutable_base()->clear_position();
    EXPECT_EQ(decodeOsiMessage(gt.SerializeAsString(), {}, out),
              "OSI: stationary_object[0] (id 40): no base.position");
    gt = sampleGroundTruth();
    gt.mutable_moving_object(2)->mutable_base()->mutable_position()->set_y(NAN);
    EXPECT_NE(decodeOsiMessage(gt.SerializeAsString(), {}, out).find("moving_object[2] (id 9)"),
              std::string::npos);
    gt = sampleGroundTruth();
    gt.mutable_moving_object(0)->mutable_base()->mutable_dimension()->set_width(-1);
    EXPECT_NE(decodeOsiMessage(gt.SerializeAsString(), {}, out).find("base.dimension"),
              std::string::npos);
    gt = sampleGroundTruth();
    gt.mutable_moving_object(0)->mutable_base()->mutable_velocity()->set_x(INFINITY);
    EXPECT_NE(decodeOsiMessage(gt.SerializeAsString(), {}, out).find("base.velocity"),
              std::string::npos);
    gt = sampleGroundTruth();
    gt.mutable_timestamp()->set_nanos(1000000000u);
    EXPECT_NE(decodeOsiMessage(gt.SerializeAsString(), {}, out).find("timestamp"),
              std::string::npos);
    EXPECT_TRUE(out.empty()); // a refused message adds nothing
}

TEST(OsiMessage, ObjectCountIsCappedBeforeParsing) {
    // Empty moving objects: two bytes each on the wire.
    std::string bytes;
    for (std::size_t i = 0; i <= kMaxOsiObjects; ++i) {
        bytes += std::string("\x2a\x00", 2);
    }
    std::vector<TrackUpdate> out;
    EXPECT_EQ(decodeOsiMessage(bytes, {}, out),
              "OSI: message with " + std::to_string(kMaxOsiObjects + 1) +
                  " objects, over the limit of " + std::to_string(kMaxOsiObjects));
    std::string huge(kMaxOsiMessageBytes + 1, '\0');
    EXPECT_NE(decodeOsiMessage(huge, {}, out).find("over the 16 MiB limit"), std::string::npos);
}

TEST(OsiMessage, UnknownEnumValuesReadAsUnknownTypes) {
    osi3::GroundTruth gt;
    setMoving(*gt.add_moving_object(), 4, {1, 0, 0}, {4, 2, 1}, {0, 0, 0}, {0, 0, 0});
    std::string bytes = gt.SerializeAsString();
    // The object again with type 99 (a later OSI's), appended as a second object.
    osi3::MovingObject m;
    setMoving(m, 5, {2, 0, 0}, {4, 2, 1}, {0, 0, 0}, {0, 0, 0});
    std::string object = m.SerializeAsString() + std::string("\x18\x63", 2);
    bytes += "\x2a" + std::string(1, char(object.size())) + object;
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decodeOsiMessage(bytes, {}, out), "");
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(*out[1].kind, "object");
    EXPECT_EQ(*out[1].label, "object 5");
}

// esmini sends host_vehicle_id and its stationary objects in the first message only.
TEST(OsiDecoder, RemembersHostAndStationaryObjects) {
    OsiDecoder decoder;
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decoder.decode(sampleGroundTruth().SerializeAsString(), out), "");
    ASSERT_EQ(out.size(), 4u);
    osi3::GroundTruth later = sampleGroundTruth();
    later.clear_host_vehicle_id();
    later.clear_stationary_object();
    later.mutable_timestamp()->set_seconds(13);
    out.clear();
    ASSERT_EQ(decoder.decode(later.SerializeAsString(), out), "");
    ASSERT_EQ(out.size(), 4u);
    EXPECT_TRUE(byId(out, "osi:1")->ego);
    const TrackUpdate* pole = byId(out, "osi:40");
    ASSERT_TRUE(pole);
    EXPECT_DOUBLE_EQ(*pole->time, 13.25);
    // The stateless function knows neither.
    out.clear();
    ASSERT_EQ(decodeOsiMessage(later.SerializeAsString(), {}, out), "");
    EXPECT_EQ(out.size(), 3u);
    EXPECT_FALSE(byId(out, "osi:1")->ego);
}

// The decoder reuses its parsed messages: nothing of a bigger message before shows in a
// smaller one after it, and a refused message in between leaves no trace.
TEST(OsiDecoder, ReusedBuffersHoldOnlyTheLatestMessage) {
    OsiDecoder decoder;
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decoder.decode(sampleGroundTruth().SerializeAsString(), out), "");
    osi3::GroundTruth small;
    small.mutable_timestamp()->set_seconds(20);
    setMoving(*small.add_moving_object(), 9, {1, 2, 3}, {1, 1, 1}, {0, 0, 0}, {0, 0, 0});
    out.clear();
    EXPECT_NE(decoder.decode("\x2a\x05", out), "");
    EXPECT_TRUE(out.empty());
    ASSERT_EQ(decoder.decode(small.SerializeAsString(), out), "");
    ASSERT_EQ(out.size(), 2u); // the walker, and the remembered pole
    EXPECT_EQ(out[0].id, "osi:9");
    expectVec(*out[0].position, {-2, 3, -1});
    EXPECT_FALSE(out[0].ego); // the host (1) is not in this message
    EXPECT_EQ(out[1].id, "osi:40");
    EXPECT_DOUBLE_EQ(*out[1].time, 20.0);
}

TEST(WireWalk, WalksAndRefusesGroups) {
    WireWalk walk(std::string_view("\x08\x96\x01\x12\x02hi\x1d\x01\x02\x03\x04", 12));
    WireField f;
    ASSERT_TRUE(walk.next(f));
    EXPECT_EQ(f.number, 1u);
    EXPECT_EQ(f.type, 0);
    ASSERT_TRUE(walk.next(f));
    EXPECT_EQ(f.number, 2u);
    EXPECT_EQ(f.payload, "hi");
    ASSERT_TRUE(walk.next(f));
    EXPECT_EQ(f.type, 5);
    EXPECT_FALSE(walk.next(f));
    EXPECT_FALSE(walk.failed());
    WireWalk group("\x0b\x0c");
    EXPECT_FALSE(group.next(f));
    EXPECT_TRUE(group.failed());
    WireWalk tooLong(std::string_view("\x12\x05hi", 4));
    EXPECT_FALSE(tooLong.next(f));
    EXPECT_TRUE(tooLong.failed());
}

} // namespace
} // namespace cliphud
