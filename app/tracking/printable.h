#pragma once
// Names from input files and the feed (keys, ids, node names), made safe to quote in a one-line
// message: control bytes become \xNN and long names are cut, so a hostile or broken line cannot
// split a log line or flood it.

#include <string>
#include <string_view>

namespace cliphud {

std::string printable(std::string_view text, std::size_t maxBytes = 80);

} // namespace cliphud
