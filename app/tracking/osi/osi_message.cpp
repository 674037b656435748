#include "app/tracking/osi/osi_message.h"

#include "app/tracking/osi/osi_wire.h"
#include "app/tracking/osi/proto/osi3_subset.pb.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>

namespace cliphud {
namespace {

// Beyond this a float position is meaningless for a HUD, and a double would not survive the
// cast to float.
constexpr double kMaxCoordinate = 1e9;
constexpr double kMaxSeconds = 1e12;

const char* const kNotOsi = "OSI: not a GroundTruth or SensorView: ";

struct Decoded {
    std::vector<TrackUpdate> moving, stationary;
    std::optional<std::uint64_t> host;
    std::optional<double> time;
};

} // namespace

// What one message is parsed into, kept by an OsiDecoder between messages: protobuf reuses a
// cleared message's objects and the vectors keep their capacity, so a feed of large messages
// does not allocate (and fault in) the same memory again for every one.
struct OsiDecoder::Scratch {
    osi3::GroundTruth groundTruth;
    osi3::SensorView sensorView;
    Decoded decoded;
    void clear() {
        decoded.moving.clear();
        decoded.stationary.clear();
        decoded.host.reset();
        decoded.time.reset();
    }
};

namespace {

// Which message the bytes are (see the header), by their wire format alone.
bool looksLikeSensorView(std::string_view bytes) {
    WireWalk walk(bytes);
    WireField f;
    bool hasObjects = false;
    std::string_view field7;
    bool has7 = false;
    while (walk.next(f)) {
        if (f.number >= 1000) {
            return true;
        }
        if (f.number >= 9 && f.number <= 20) {
            return false;
        }
        if ((f.number == 4 || f.number == 5) && f.type == 2) {
            hasObjects = true;
        }
        if (f.number == 7 && f.type == 2 && !has7) {
            has7 = true;
            field7 = f.payload;
        }
    }
    if (!has7) {
        return false;
    }
    WireWalk inner(field7);
    while (inner.next(f)) {
        if (f.number == 2 && f.type == 2) {
            WireWalk stamp(f.payload);
            WireField g;
            while (stamp.next(g)) {
                if (g.type == 2) {
                    return false; // a BaseStationary: field 7 is a traffic light
                }
            }
            return !stamp.failed();
        }
    }
    return !hasObjects;
}

// How many objects protobuf would allocate for a GroundTruth in `bytes` (fields 4 and 5), or
// SIZE_MAX on bad wire format.
std::size_t countObjects(std::string_view bytes) {
    WireWalk walk(bytes);
    WireField f;
    std::size_t n = 0;
    while (walk.next(f)) {
        n += (f.number == 4 || f.number == 5) && f.type == 2;
    }
    return walk.failed() ? SIZE_MAX : n;
}

std::size_t countSensorViewObjects(std::string_view bytes) {
    WireWalk walk(bytes);
    WireField f;
    std::size_t n = 0;
    while (walk.next(f)) {
        if (f.number == 7 && f.type == 2) {
            const std::size_t inner = countObjects(f.payload);
            if (inner == SIZE_MAX) {
                return SIZE_MAX;
            }
            n += inner;
        }
    }
    return walk.failed() ? SIZE_MAX : n;
}

bool finite(double v, double limit = kMaxCoordinate) {
    return std::isfinite(v) && std::fabs(v) <= limit;
}

std::string vector3(const osi3::Vector3d& v, const glm::mat3& toScene, glm::vec3& out) {
    if (!finite(v.x()) || !finite(v.y()) || !finite(v.z())) {
        return "expected finite coordinates within 1e9 m";
    }
    out = toScene * glm::vec3(float(v.x()), float(v.y()), float(v.z()));
    return "";
}

// OSI's object-to-parent rotation, Rz(yaw) Ry(pitch) Rx(roll), as a rotation of the object's
// own glTF-style axes (x right, y up, -z forward) in scene axes: toScene * R * ownToOsi.
glm::quat orientation(const osi3::Orientation3d& o, const glm::mat3& toScene) {
    const double cy = std::cos(o.yaw()), sy = std::sin(o.yaw());
    const double cp = std::cos(o.pitch()), sp = std::sin(o.pitch());
    const double cr = std::cos(o.roll()), sr = std::sin(o.roll());
    // Columns of Rz Ry Rx (the object's x, y and z in the parent frame).
    glm::mat3 r(
        glm::vec3(float(cy * cp), float(sy * cp), float(-sp)),
        glm::vec3(float(cy * sp * sr - sy * cr), float(sy * sp * sr + cy * cr), float(cp * sr)),
        glm::vec3(float(cy * sp * cr + sy * sr), float(sy * sp * cr - cy * sr), float(cp * cr)));
    // Own x (right) is OSI's -y, own y (up) is OSI's z, own z (backward) is OSI's -x.
    const glm::mat3 ownToOsi(glm::vec3(0, -1, 0), glm::vec3(0, 0, 1), glm::vec3(-1, 0, 0));
    return glm::normalize(glm::quat_cast(toScene * r * ownToOsi));
}

const char* movingClass(const osi3::MovingObject& m) {
    switch (m.type()) {
    case osi3::MovingObject::TYPE_PEDESTRIAN:
        return "pedestrian";
    case osi3::MovingObject::TYPE_ANIMAL:
        return "animal";
    case osi3::MovingObject::TYPE_VEHICLE:
        break;
    default:
        return "object";
    }
    using V = osi3::MovingObject::VehicleClassification;
    switch (m.vehicle_classification().type()) {
    case V::TYPE_SMALL_CAR:
        return "small car";
    case V::TYPE_COMPACT_CAR:
        return "compact car";
    case V::TYPE_CAR:
        return "car";
    case V::TYPE_LUXURY_CAR:
        return "luxury car";
    case V::TYPE_DELIVERY_VAN:
        return "van";
    case V::TYPE_HEAVY_TRUCK:
        return "truck";
    case V::TYPE_SEMITRACTOR:
        return "semitractor";
    case V::TYPE_SEMITRAILER:
        return "semitrailer";
    case V::TYPE_TRAILER:
        return "trailer";
    case V::TYPE_MOTORBIKE:
        return "motorbike";
    case V::TYPE_BICYCLE:
        return "bicycle";
    case V::TYPE_BUS:
        return "bus";
    case V::TYPE_TRAM:
        return "tram";
    case V::TYPE_TRAIN:
        return "train";
    case V::TYPE_WHEELCHAIR:
        return "wheelchair";
    case V::TYPE_STANDUP_SCOOTER:
        return "scooter";
    case V::TYPE_MICROMOBILITY_DEVICE:
        return "micromobility";
    case V::TYPE_WORK_MACHINE:
        return "work machine";
    case V::TYPE_WATERCRAFT:
        return "watercraft";
    case V::TYPE_AIRCRAFT:
        return "aircraft";
    case V::TYPE_LAND_VEHICLE:
        return "land vehicle";
    default:
        return "vehicle";
    }
}

const char* movingKind(const osi3::MovingObject& m) {
    switch (m.type()) {
    case osi3::MovingObject::TYPE_VEHICLE:
        return "vehicle";
    case osi3::MovingObject::TYPE_PEDESTRIAN:
        return "pedestrian";
    case osi3::MovingObject::TYPE_ANIMAL:
        return "animal";
    default:
        return "object";
    }
}

const char* stationaryClass(const osi3::StationaryObject& s) {
    using C = osi3::StationaryObject::Classification;
    switch (s.classification().type()) {
    case C::TYPE_BRIDGE:
        return "bridge";
    case C::TYPE_BUILDING:
        return "building";
    case C::TYPE_POLE:
        return "pole";
    case C::TYPE_PYLON:
        return "pylon";
    case C::TYPE_DELINEATOR:
        return "delineator";
    case C::TYPE_TREE:
        return "tree";
    case C::TYPE_BARRIER:
        return "barrier";
    case C::TYPE_VEGETATION:
        return "vegetation";
    case C::TYPE_CURBSTONE:
        return "curbstone";
    case C::TYPE_WALL:
        return "wall";
    case C::TYPE_VERTICAL_STRUCTURE:
        return "vertical structure";
    case C::TYPE_RECTANGULAR_STRUCTURE:
        return "structure";
    case C::TYPE_OVERHEAD_STRUCTURE:
        return "overhead structure";
    case C::TYPE_REFLECTIVE_STRUCTURE:
        return "reflector";
    case C::TYPE_CONSTRUCTION_SITE_ELEMENT:
        return "construction element";
    case C::TYPE_SPEED_BUMP:
        return "speed bump";
    case C::TYPE_EMITTING_STRUCTURE:
        return "light";
    default:
        return "stationary";
    }
}

// The fields every object has, from its id and base (BaseMoving or BaseStationary: the same
// first three fields).
template <typename Base>
std::string readBase(bool hasId, std::uint64_t id, bool hasBase, const Base& base,
                     const OsiOptions& options, TrackUpdate& u) {
    if (!hasId) {
        return "no id";
    }
    u.id = "osi:" + std::to_string(id);
    if (!hasBase || !base.has_position()) {
        return "no base.position";
    }
    glm::vec3 p;
    if (std::string e = vector3(base.position(), options.toScene, p); !e.empty()) {
        return "base.position: " + e;
    }
    u.position = p;
    const osi3::Orientation3d& o = base.orientation();
    if (!finite(o.roll(), 1e3) || !finite(o.pitch(), 1e3) || !finite(o.yaw(), 1e3)) {
        return "base.orientation: expected finite angles in radians";
    }
    u.orientation = orientation(o, options.toScene);
    if (base.has_dimension()) {
        const osi3::Dimension3d& d = base.dimension();
        for (double v : {d.length(), d.width(), d.height()}) {
            if (!finite(v) || v < 0.0) {
                return "base.dimension: expected finite lengths >= 0 m";
            }
        }
        u.halfExtent = 0.5f * glm::vec3(float(d.width()), float(d.height()), float(d.length()));
    }
    return "";
}

std::string where(const char* list, int index, const TrackUpdate& u) {
    return std::string("OSI: ") + list + "[" + std::to_string(index) + "]" +
           (u.id.empty() ? "" : " (id " + u.id.substr(4) + ")") + ": ";
}

std::string readGroundTruth(const osi3::GroundTruth& gt, std::optional<double> time,
                            const OsiOptions& options, Decoded& out) {
    out.moving.reserve(std::size_t(gt.moving_object_size()));
    out.stationary.reserve(std::size_t(gt.stationary_object_size()));
    for (int i = 0; i < gt.moving_object_size(); ++i) {
        const osi3::MovingObject& m = gt.moving_object(i);
        TrackUpdate u;
        std::string e = readBase(m.has_id() && m.id().has_value(), m.id().value(), m.has_base(),
                                 m.base(), options, u);
        if (e.empty() && m.base().has_velocity() &&
            !(e = vector3(m.base().velocity(), options.toScene, u.velocity.emplace())).empty()) {
            e = "base.velocity: " + e;
        }
        if (!e.empty()) {
            return where("moving_object", i, u) + e;
        }
        u.kind = movingKind(m);
        u.label = std::string(movingClass(m)) + " " + u.id.substr(4);
        u.time = time;
        out.moving.push_back(std::move(u));
    }
    for (int i = 0; i < gt.stationary_object_size(); ++i) {
        const osi3::StationaryObject& s = gt.stationary_object(i);
        TrackUpdate u;
        std::string e = readBase(s.has_id() && s.id().has_value(), s.id().value(), s.has_base(),
                                 s.base(), options, u);
        if (!e.empty()) {
            return where("stationary_object", i, u) + e;
        }
        u.kind = "stationary";
        u.label = std::string(stationaryClass(s)) + " " + u.id.substr(4);
        u.time = time;
        out.stationary.push_back(std::move(u));
    }
    return "";
}

std::string readTime(const osi3::Timestamp& t, std::optional<double>& time) {
    if (std::fabs(double(t.seconds())) > kMaxSeconds || t.nanos() >= 1000000000u) {
        return "OSI: timestamp: expected seconds within 1e12 and nanos below 1e9";
    }
    time = double(t.seconds()) + 1e-9 * double(t.nanos());
    return "";
}

std::string decode(std::string_view bytes, const OsiOptions& options, osi3::GroundTruth& gt,
                   osi3::SensorView& sv, Decoded& out) {
    if (bytes.size() > kMaxOsiMessageBytes) {
        return "OSI: message of " + std::to_string(bytes.size()) + " bytes, over the " +
               std::to_string(kMaxOsiMessageBytes >> 20) + " MiB limit";
    }
    const bool sensorView =
        options.message == OsiOptions::Message::SensorView ||
        (options.message == OsiOptions::Message::Auto && looksLikeSensorView(bytes));
    const std::size_t objects = sensorView ? countSensorViewObjects(bytes) : countObjects(bytes);
    if (objects == SIZE_MAX) {
        WireWalk walk(bytes);
        WireField f;
        while (walk.next(f)) {
        }
        return std::string(kNotOsi) + "bad protobuf wire format at byte " +
               std::to_string(walk.failed() ? walk.failedAt() : 0);
    }
    if (objects > kMaxOsiObjects) {
        return "OSI: message with " + std::to_string(objects) + " objects, over the limit of " +
               std::to_string(kMaxOsiObjects);
    }
    std::optional<double> time;
    std::string e;
    if (sensorView) {
        if (!sv.ParseFromArray(bytes.data(), int(bytes.size()))) {
            return std::string(kNotOsi) + "protobuf could not parse it as a SensorView";
        }
        const osi3::GroundTruth& inner = sv.global_ground_truth();
        if (sv.has_timestamp()) {
            e = readTime(sv.timestamp(), time);
        } else if (inner.has_timestamp()) {
            e = readTime(inner.timestamp(), time);
        }
        if (sv.has_host_vehicle_id() && sv.host_vehicle_id().has_value()) {
            out.host = sv.host_vehicle_id().value();
        } else if (inner.has_host_vehicle_id() && inner.host_vehicle_id().has_value()) {
            out.host = inner.host_vehicle_id().value();
        }
        out.time = time;
        return e.empty() ? readGroundTruth(inner, time, options, out) : e;
    }
    if (!gt.ParseFromArray(bytes.data(), int(bytes.size()))) {
        return std::string(kNotOsi) + "protobuf could not parse it as a GroundTruth";
    }
    if (gt.has_timestamp() && !(e = readTime(gt.timestamp(), time)).empty()) {
        return e;
    }
    if (gt.has_host_vehicle_id() && gt.host_vehicle_id().has_value()) {
        out.host = gt.host_vehicle_id().value();
    }
    out.time = time;
    return readGroundTruth(gt, time, options, out);
}

void markEgo(std::vector<TrackUpdate>& updates, std::optional<std::uint64_t> host) {
    if (!host) {
        return;
    }
    const std::string id = "osi:" + std::to_string(*host);
    for (TrackUpdate& u : updates) {
        u.ego = u.id == id;
    }
}

void append(std::vector<TrackUpdate>& to, std::vector<TrackUpdate>& from) {
    to.reserve(to.size() + from.size());
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

} // namespace

std::string decodeOsiMessage(std::string_view bytes, const OsiOptions& options,
                             std::vector<TrackUpdate>& out) {
    Decoded d;
    osi3::GroundTruth gt;
    osi3::SensorView sv;
    if (std::string e = decode(bytes, options, gt, sv, d); !e.empty()) {
        return e;
    }
    markEgo(d.moving, d.host);
    append(out, d.moving);
    append(out, d.stationary);
    return "";
}

OsiDecoder::OsiDecoder(const OsiOptions& options)
    : mOptions(options), mScratch(std::make_unique<Scratch>()) {}

OsiDecoder::~OsiDecoder() = default;
OsiDecoder::OsiDecoder(OsiDecoder&&) noexcept = default;
OsiDecoder& OsiDecoder::operator=(OsiDecoder&&) noexcept = default;

std::string OsiDecoder::decode(std::string_view bytes, std::vector<TrackUpdate>& out) {
    mScratch->clear();
    Decoded& d = mScratch->decoded;
    if (std::string e =
            cliphud::decode(bytes, mOptions, mScratch->groundTruth, mScratch->sensorView, d);
        !e.empty()) {
        return e;
    }
    if (d.host) {
        mHost = d.host;
    }
    markEgo(d.moving, mHost);
    append(out, d.moving);
    if (!d.stationary.empty()) {
        mStationary = d.stationary;
    } else if (!mStationary.empty()) {
        // The stationary objects of an earlier message, at this message's time.
        d.stationary = mStationary;
        for (TrackUpdate& u : d.stationary) {
            u.time = d.time;
        }
    }
    append(out, d.stationary);
    return "";
}

} // namespace cliphud
