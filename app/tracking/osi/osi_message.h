#pragma once
// ASAM OSI messages read into tracked-object updates: an osi3::GroundTruth, or an
// osi3::SensorView's global ground truth, serialised as protobuf (proto/osi3_subset.proto, a
// wire-compatible subset of OSI 3.x).
//
// Each moving and stationary object becomes one update:
//   id          "osi:<id.value>" (OSI ids are unique across a ground truth's entities)
//   position    base.position, the centre of the bounding box, through OsiOptions::toScene
//   orientation base.orientation (yaw, then pitch, then roll; radians) as a rotation of the
//               object's own axes, which follow glTF's like every tracked object's: x right,
//               y up, -z forward. So orientation * (0, 0, -1) is the object's OSI x (forward)
//               in scene axes; an object without base.orientation is at yaw = pitch = roll = 0
//   halfExtent  half of base.dimension: (width, height, length) / 2 along those own axes;
//               none (a point marker) without base.dimension
//   velocity    base.velocity (moving objects), through toScene
//   kind/label  moving: vehicle, pedestrian, animal, else object; stationary: stationary.
//               label "<class> <id>": the vehicle classification ("car 12", "heavy truck 3"),
//               the stationary classification ("pole 40"), else the kind
//   time        the message's timestamp (seconds + nanos / 1e9; a SensorView's own timestamp,
//               else its ground truth's); none without one
//   ego         the object whose id is host_vehicle_id (the SensorView's, else its ground
//               truth's)
//
// GroundTruth or SensorView (OsiOptions::message, auto by default): the two share field
// numbers 1-8 with other meanings, so auto looks at the wire format before parsing: a field
// numbered 1000 or more (SensorView's sensor views) means SensorView; one numbered 9 to 20
// (ground-truth-only: lanes, environment, ...) means GroundTruth; no field 7 means GroundTruth;
// else field 7 is a SensorView's global_ground_truth or a GroundTruth's traffic_light, told
// apart by that field's own field 2: a Timestamp (varints) in a ground truth, a BaseStationary
// (messages) in a traffic light; without one, top-level objects (fields 4/5) mean GroundTruth.
//
// Limits: a message over kMaxOsiMessageBytes or with more than kMaxOsiObjects objects is
// refused before protobuf allocates them; a malformed message, an object without id or
// position, a non-finite number or a negative dimension refuses the whole message with one
// line ("OSI: not a GroundTruth or SensorView: ..."; "OSI: moving_object[3] (id 7): ...").

#include "app/tracking/osi/osi_datagrams.h"
#include "app/tracking/osi/osi_options.h"
#include "app/tracking/track_update.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cliphud {

constexpr std::size_t kMaxOsiMessageBytes = std::size_t(16) << 20;
constexpr std::size_t kMaxOsiObjects = 100000;

// Appends the message's objects to `out`. Returns "" or one line saying what is wrong (then
// `out` is as it was). Stateless: see OsiDecoder for a feed of messages.
std::string decodeOsiMessage(std::string_view bytes, const OsiOptions& options,
                             std::vector<TrackUpdate>& out);

// A feed of OSI messages. Senders leave out what does not change: esmini (by default, its
// --osi_static_reporting 0) puts host_vehicle_id and the stationary objects in its first
// message only. So the decoder remembers the last host vehicle id, and re-sends the last
// stationary objects (stamped with the new message's time) while a message carries none; a
// message that carries stationary objects replaces them.
class OsiDecoder {
public:
    explicit OsiDecoder(const OsiOptions& options = {});
    ~OsiDecoder();
    OsiDecoder(OsiDecoder&&) noexcept;
    OsiDecoder& operator=(OsiDecoder&&) noexcept;
    // As decodeOsiMessage, with what earlier messages said.
    std::string decode(std::string_view bytes, std::vector<TrackUpdate>& out);

private:
    struct Scratch;
    OsiOptions mOptions;
    std::unique_ptr<Scratch> mScratch;
    std::optional<std::uint64_t> mHost;
    std::vector<TrackUpdate> mStationary;
};

} // namespace cliphud
