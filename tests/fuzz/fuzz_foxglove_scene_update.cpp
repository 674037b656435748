// Fuzz target: foxglove.SceneUpdate JSON text through readSceneUpdateText, which reports errors
// as a value and must never throw. An error must be one line and add no update; an accepted
// message gives only updates whose numbers are finite.

#include "app/tracking/foxglove/scene_update.h"
#include "tests/fuzz/fuzz_check.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    std::vector<cliphud::TrackUpdate> out;
    std::string error = cliphud::readSceneUpdateText(text, out);
    if (!error.empty()) {
        cliphud::fuzz::requireOneLine(error);
        if (!out.empty()) {
            std::abort();
        }
        return 0;
    }
    for (const cliphud::TrackUpdate& u : out) {
        const bool finite =
            (!u.position || std::isfinite(u.position->x + u.position->y + u.position->z)) &&
            (!u.halfExtent || std::isfinite(u.halfExtent->x + u.halfExtent->y + u.halfExtent->z)) &&
            (!u.orientation || std::isfinite(u.orientation->w));
        if (!finite || u.id.rfind(cliphud::kFoxgloveIdPrefix, 0) != 0) {
            std::abort();
        }
    }
    return 0;
}
