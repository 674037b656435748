#pragma once
// How one OSI feed is read: which message the bytes are, and how OSI's axes land on the
// scene's. Given per feed as suffixes of --feed (see feed_spec.h):
//
//   osi+udp:48198,axes=-z-x+y,message=auto      (the defaults)
//
// axes: the scene axes that OSI's x, y and z become, three signed letters. OSI ground truth is
// x forward (or east), y left, z up; the scene is glTF's y up, and a car's forward is -z, so
// the default "-z-x+y" puts OSI's x on -Z, y on -X and z on +Y. Any signed permutation that is
// a rotation (no mirror, which would turn every box inside out) is accepted, e.g. "+x-z+y"
// for a world whose east is the scene's +X.
// message: groundtruth, sensorview, or auto (see osi_message.h for how auto decides). A trace
// file named by OSI's convention (<timestamp>_sv_... or _gt_...) sets it from its name.

#include <glm/mat3x3.hpp>

#include <string>

namespace cliphud {

struct OsiOptions {
    enum class Message { Auto, GroundTruth, SensorView };
    // Columns are the scene vectors of OSI's x, y and z.
    glm::mat3 toScene{glm::vec3(0, 0, -1), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0)};
    Message message = Message::Auto;
};

// Applies one "key=value" suffix (axes=..., message=...). Returns "" or one line saying what is
// wrong with it.
std::string setOsiOption(OsiOptions& options, const std::string& key, const std::string& value);

// The suffixes that differ from the defaults, each with its leading comma ("" for defaults),
// so FeedSpec::name() round-trips through parseFeedSpec.
std::string osiOptionsSuffix(const OsiOptions& options);

// "-z-x+y" for the default mapping.
std::string osiAxesText(const glm::mat3& toScene);

} // namespace cliphud
