#pragma once
// ASAM OSI messages read into tracked-object updates: an osi3::GroundTruth, or an
// osi3::SensorView's global ground truth, serialised as protobuf. Moving and stationary
// objects become objects (id "osi:<id>", label from the type or classification), their
// base position, orientation, dimension and velocity mapped from OSI's axes onto the scene's
// (OsiOptions); the message timestamp is every update's time; the host vehicle is marked ego.

#include "app/tracking/track_update.h"

#include <glm/mat3x3.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace cliphud {

struct OsiOptions {
    // OSI (x forward, y left, z up) to scene (glTF: x right, y up, z backward): columns are the
    // scene vectors of OSI's x, y and z.
    glm::mat3 toScene{glm::vec3(0, 0, -1), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0)};
};

// Appends the message's objects to `out`. Returns "" or one line saying what is wrong
// ("not an OSI GroundTruth or SensorView: ...").
std::string decodeOsiMessage(std::string_view bytes, const OsiOptions& options,
                             std::vector<TrackUpdate>& out);

// OSI over UDP: a datagram is one whole message, or one of esmini's numbered chunks of one.
class OsiDatagrams {
public:
    // True when `datagram` completes a message (then in `message`); false while chunks of one
    // are still missing, or when the datagram is bad (then `error` is one line).
    bool add(std::string_view datagram, std::string& message, std::string& error);
};

} // namespace cliphud
