// Fuzz target: live-feed lines through parseFeedLine, which reports errors as a value and must
// never throw. An error must be one line of text.

#include "app/tracking/feed_line.h"
#include "tests/fuzz/fuzz_check.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view line(reinterpret_cast<const char*>(data), size);
    cliphud::FeedLine parsed = cliphud::parseFeedLine(line);
    if (parsed.kind == cliphud::FeedLine::Kind::Error) {
        cliphud::fuzz::requireOneLine(parsed.error);
    }
    return 0;
}
