// Fuzz target: `--set key=value` through Settings::assign, one assignment per input line, all
// on one Settings object (so later values meet what earlier ones changed). Rejected values must
// give one line of SettingError, and every stored value must read back within its range.

#include "render/settings.h"
#include "tests/fuzz/fuzz_check.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    cliphud::Settings settings;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) {
            end = text.size();
        }
        try {
            settings.assign(text.substr(start, end - start));
        } catch (const cliphud::SettingError& e) {
            cliphud::fuzz::requireOneLine(e.what());
        }
        start = end + 1;
    }
    for (const cliphud::SettingSpec& spec : cliphud::settingSpecs()) {
        double v = settings.number(spec.key);
        bool ranged =
            spec.type == cliphud::SettingType::Int || spec.type == cliphud::SettingType::Float;
        if (!std::isfinite(v) || (ranged && (v < spec.minimum || v > spec.maximum))) {
            std::fprintf(stderr, "fuzz: %s holds %g, outside its range\n", spec.key.c_str(), v);
            std::abort();
        }
        // What text() prints, set() must accept again.
        settings.set(spec.key, settings.text(spec.key));
    }
    return 0;
}
