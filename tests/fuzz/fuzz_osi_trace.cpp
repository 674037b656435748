// Fuzz target: bytes as an OSI trace file (length-prefixed messages) through OsiTraceReader and
// OsiDecoder, as the file replay reads them. Reading ends (End or Error) within one call per
// message; errors are one line.

#include "app/tracking/osi/osi_message.h"
#include "app/tracking/osi/osi_trace.h"
#include "tests/fuzz/fuzz_check.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream file(std::string(reinterpret_cast<const char*>(data), size));
    cliphud::OsiTraceReader reader(file);
    cliphud::OsiDecoder decoder;
    std::string message, error;
    for (std::size_t calls = 0;; ++calls) {
        if (calls > size / 4 + 1) {
            std::fprintf(stderr, "fuzz: the OSI trace reader does not end\n");
            std::abort();
        }
        const auto result = reader.next(message, error);
        if (result == cliphud::OsiTraceReader::Result::End) {
            break;
        }
        if (result == cliphud::OsiTraceReader::Result::Error) {
            cliphud::fuzz::requireOneLine(error);
            break;
        }
        std::vector<cliphud::TrackUpdate> out;
        std::string decodeError = decoder.decode(message, out);
        if (!decodeError.empty()) {
            cliphud::fuzz::requireOneLine(decodeError);
        }
    }
    return 0;
}
