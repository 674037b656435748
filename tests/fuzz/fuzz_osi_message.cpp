// Fuzz target: bytes as an OSI GroundTruth or SensorView through decodeOsiMessage, read all
// three ways (auto-detected, forced GroundTruth, forced SensorView). Bad input is an error value,
// never a throw or a crash; an error is one line, and an accepted message gives updates with
// finite numbers only.

#include "app/tracking/osi/osi_message.h"
#include "tests/fuzz/fuzz_check.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

void requireFinite(const glm::vec3& v) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        std::fprintf(stderr, "fuzz: a decoded OSI object has a non-finite vector\n");
        std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view bytes(reinterpret_cast<const char*>(data), size);
    for (auto message :
         {cliphud::OsiOptions::Message::Auto, cliphud::OsiOptions::Message::GroundTruth,
          cliphud::OsiOptions::Message::SensorView}) {
        cliphud::OsiOptions options;
        options.message = message;
        std::vector<cliphud::TrackUpdate> out;
        std::string error = cliphud::decodeOsiMessage(bytes, options, out);
        if (!error.empty()) {
            cliphud::fuzz::requireOneLine(error);
            if (!out.empty()) {
                std::fprintf(stderr, "fuzz: a refused OSI message added updates\n");
                std::abort();
            }
            continue;
        }
        for (const cliphud::TrackUpdate& u : out) {
            requireFinite(*u.position);
            requireFinite(u.velocity.value_or(glm::vec3(0.0f)));
            requireFinite(u.halfExtent.value_or(glm::vec3(0.0f)));
            const glm::quat q = u.orientation.value_or(glm::quat(1, 0, 0, 0));
            if (!std::isfinite(q.w) || std::fabs(glm::length(q) - 1.0f) > 1e-3f) {
                std::fprintf(stderr, "fuzz: a decoded OSI orientation is not a unit quaternion\n");
                std::abort();
            }
        }
    }
    return 0;
}
