#pragma once
// One log for the whole program. The renderer writes here; app/ decides where it goes
// (stderr by default), so render/ never needs to know about terminals or files.

#include <functional>
#include <string>
#include <string_view>

namespace cliphud {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = std::function<void(LogLevel, std::string_view)>;

// Replaces the sink; an empty sink restores the default (stderr, Info and above).
void setLogSink(LogSink sink);
void logMessage(LogLevel level, std::string_view message);

inline void logInfo(std::string_view m) {
    logMessage(LogLevel::Info, m);
}
inline void logWarning(std::string_view m) {
    logMessage(LogLevel::Warning, m);
}
inline void logError(std::string_view m) {
    logMessage(LogLevel::Error, m);
}

const char* logLevelName(LogLevel level);

} // namespace cliphud
