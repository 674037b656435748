#pragma once
// `--set key=value` on the command line: applied in order, a bad one is a usage error naming
// the key and what it accepts.

#include "render/settings.h"

#include <string>
#include <vector>

namespace cliphud {

void applySettingOverrides(Settings& settings, const std::vector<std::string>& assignments);

} // namespace cliphud
