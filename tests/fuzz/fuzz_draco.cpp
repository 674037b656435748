// Fuzz target: KHR_draco_mesh_compression streams through importGltf, in a
// .glb whose JSON a small header of the input sets (compressed_input.h). Beyond fuzz_import.h's
// contract, it is a bug to make an allocation the size budget should have stopped (libFuzzer's
// -rss_limit_mb and -malloc_limit_mb catch those).

#include "tests/fuzz/compressed_input.h"
#include "tests/fuzz/fuzz_import.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes = cliphud::fuzz::dracoGlb(data, size);
    if (!bytes.empty()) {
        cliphud::fuzz::importRejectsInOneLine("fuzz_draco.glb", std::move(bytes));
    }
    return 0;
}
