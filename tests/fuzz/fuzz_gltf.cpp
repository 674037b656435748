// Fuzz target: .gltf text and .glb bytes through tinygltf and our validation (importGltf), with
// no external resources. Rejected files must give one line of SceneError; anything else that
// escapes (another exception, a crash, a sanitizer report) is a bug.

#include "tests/fuzz/fuzz_import.h"

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    cliphud::fuzz::importRejectsInOneLine("fuzz.gltf",
                                          std::vector<std::uint8_t>(data, data + size));
    return 0;
}
