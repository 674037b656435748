#pragma once
// Text from input files and the feed (keys, ids, node names, parser messages quoting them),
// made safe to put in a one-line message: control bytes become \xNN, so a hostile or broken
// input cannot split or garble a log line. The error types and the log sink apply
// escapeControlBytes to everything they carry; printable also cuts long names so one cannot
// flood a line.

#include <string>
#include <string_view>

namespace cliphud {

std::string escapeControlBytes(std::string_view text);
std::string printable(std::string_view text, std::size_t maxBytes = 80);

} // namespace cliphud
