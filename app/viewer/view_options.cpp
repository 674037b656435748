#include "app/viewer/view_options.h"

#include "app/cli/command_line.h"
#include "app/exit_codes.h"

#include <cmath>
#include <cstdlib>

namespace cliphud {

double parseSeconds(const std::string& option, const std::string& text) {
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v <= 0.0 ||
        v > 10.0) {
        throw UsageError("--" + option + ": expected seconds above 0 and at most 10, got '" + text +
                         "'");
    }
    return v;
}

std::vector<std::pair<int, std::string>> parseShots(const std::vector<std::string>& values) {
    std::vector<std::pair<int, std::string>> shots;
    for (const std::string& v : values) {
        auto eq = v.find('=');
        if (eq == std::string::npos || eq + 1 == v.size()) {
            throw UsageError("--shot: expected N=FILE, got '" + v + "'");
        }
        shots.emplace_back(parseInt("shot", v.substr(0, eq), 1, 100000000), v.substr(eq + 1));
    }
    return shots;
}

} // namespace cliphud
