// Fuzz target: tracks files (--tracks FILE.json) through parseTracksFile. Rejected files must
// give one line of BadInputError; anything else that escapes is a bug.

#include "app/exit_codes.h"
#include "app/tracking/tracks_file.h"
#include "tests/fuzz/fuzz_check.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        cliphud::parseTracksFile(text, "fuzz.json");
    } catch (const cliphud::BadInputError& e) {
        cliphud::fuzz::requireOneLine(e.what());
    }
    return 0;
}
