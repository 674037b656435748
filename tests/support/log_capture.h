// Collects the warnings cliphud logs while it lives (the sink is process-wide, so one at a time),
// for tests that assert a file was read with, or without, a warning.
#pragma once

#include "render/log.h"

#include <string>
#include <string_view>
#include <vector>

namespace cliphud::test {

class LogCapture {
public:
    LogCapture() {
        setLogSink([this](LogLevel level, std::string_view m) {
            if (level == LogLevel::Warning) {
                warnings.emplace_back(m);
            }
        });
    }
    ~LogCapture() { setLogSink({}); }
    LogCapture(const LogCapture&) = delete;
    LogCapture& operator=(const LogCapture&) = delete;
    std::vector<std::string> warnings;
};

} // namespace cliphud::test
