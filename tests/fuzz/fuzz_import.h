#pragma once
// The body the glTF fuzz targets share: import one file with the log silenced (warnings for
// ignored features would flood the fuzzer's output) and require a rejection to be one line of
// SceneError. Anything else that escapes, a crash or a sanitizer report is a bug.

#include "render/log.h"
#include "render/scene/gltf_import.h"
#include "tests/fuzz/fuzz_check.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cliphud::fuzz {

inline void importRejectsInOneLine(std::string displayName, std::vector<std::uint8_t> bytes) {
    static const bool quiet = [] {
        setLogSink([](LogLevel, std::string_view) {});
        return true;
    }();
    (void)quiet;
    GltfSource source;
    source.displayName = std::move(displayName);
    source.bytes = std::move(bytes);
    try {
        importGltf(source);
    } catch (const SceneError& e) {
        requireOneLine(e.what());
    }
}

} // namespace cliphud::fuzz
