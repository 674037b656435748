#pragma once
// ImGui widgets generated from the settings table: one collapsing section per key prefix
// ("ssr", "render", ...), one widget per row, its help line as the tooltip. A new setting
// appears in the panel without touching this file; rows marked comparisonOnly (variants kept to
// measure what they cost) are left out.

#include "render/settings.h"

#include <string>

namespace cliphud {

// Draws the widgets of every setting whose key starts with `prefix` + "."; returns true when
// the user changed one.
bool drawSettingsSection(Settings& settings, const std::string& prefix);

} // namespace cliphud
