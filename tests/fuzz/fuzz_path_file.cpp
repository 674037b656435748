// Fuzz target: camera path files (--path FILE.json) through parsePathJson. Rejected files must
// give one line of BadInputError. An accepted path must then play without surprises: the
// evaluator takes it, poses are finite with a unit orientation at any time, its events apply
// to the settings (they were checked when the file was read), and the file written back from
// it parses again to the same number of keys and events.

#include "app/exit_codes.h"
#include "app/io/path_file.h"
#include "render/path/camera_path.h"
#include "render/path/path_events.h"
#include "render/settings.h"
#include "tests/fuzz/fuzz_check.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

void fail(const char* what) {
    std::fprintf(stderr, "fuzz: accepted path: %s\n", what);
    std::abort();
}

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    cliphud::CameraPath path;
    try {
        path = cliphud::parsePathJson(text, "fuzz.json");
    } catch (const cliphud::BadInputError& e) {
        cliphud::fuzz::requireOneLine(e.what());
        return 0;
    }
    cliphud::PathEvaluator evaluator(path);
    cliphud::PathEventPlayer events(path.events);
    cliphud::Settings settings;
    double start = evaluator.start();
    double end = evaluator.end();
    for (double f : {-0.5, 0.0, 0.25, 0.5, 0.999, 1.0, 1.5}) {
        double t = evaluator.wrap(start + f * (end - start));
        cliphud::CameraPose pose = evaluator.at(t);
        if (!finite(pose.eye) || !std::isfinite(pose.fovY)) {
            fail("pose not finite");
        }
        double norm = glm::length(pose.orientation);
        if (!(std::abs(norm - 1.0) < 1e-6)) {
            fail("orientation not a unit quaternion");
        }
        events.update(t, settings);
    }
    cliphud::CameraPath again = cliphud::parsePathJson(cliphud::pathToJson(path), "again.json");
    if (again.keys.size() != path.keys.size() || again.events.size() != path.events.size()) {
        fail("written back, it reads as a different path");
    }
    return 0;
}
