#include "app/cli/setting_overrides.h"

#include "app/exit_codes.h"

namespace cliphud {

void applySettingOverrides(Settings& settings, const std::vector<std::string>& assignments) {
    for (const std::string& a : assignments) {
        try {
            settings.assign(a);
        } catch (const SettingError& e) {
            throw UsageError(std::string("--set: ") + e.what());
        }
    }
}

} // namespace cliphud
