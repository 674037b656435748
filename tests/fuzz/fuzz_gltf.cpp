// Fuzz target: .gltf text and .glb bytes through tinygltf and our validation (importGltf), with
// no external resources. Rejected files must give one line of SceneError; anything else that
// escapes (another exception, a crash, a sanitizer report) is a bug.

#include "render/log.h"
#include "render/scene/gltf_import.h"
#include "tests/fuzz/fuzz_check.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = [] {
        // Warnings for ignored features would flood the fuzzer's output.
        cliphud::setLogSink([](cliphud::LogLevel, std::string_view) {});
        return true;
    }();
    (void)quiet;
    cliphud::GltfSource source;
    source.displayName = "fuzz.gltf";
    source.bytes.assign(data, data + size);
    try {
        cliphud::importGltf(source);
    } catch (const cliphud::SceneError& e) {
        cliphud::fuzz::requireOneLine(e.what());
    }
    return 0;
}
