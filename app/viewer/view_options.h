#pragma once
// Parsers for the viewer's scripted-run options (--step, --shot), which let tests and
// recordings drive the viewer frame by frame. Bad values are UsageErrors naming the option.

#include <string>
#include <utility>
#include <vector>

namespace cliphud {

// A time step in seconds, above 0 and at most 10.
double parseSeconds(const std::string& option, const std::string& text);

// "N=FILE" each (N >= 1, the frame to save), in the order given.
std::vector<std::pair<int, std::string>> parseShots(const std::vector<std::string>& values);

} // namespace cliphud
