#include "render/log.h"

#include "render/printable.h"

#include <cstdio>
#include <mutex>

namespace cliphud {
namespace {

std::mutex gLogMutex;
LogSink gSink;

void defaultSink(LogLevel level, std::string_view message) {
    if (level == LogLevel::Debug) {
        return;
    }
    std::fprintf(stderr, "cliphud: %s: %.*s\n", logLevelName(level), int(message.size()),
                 message.data());
}

} // namespace

const char* logLevelName(LogLevel level) {
    switch (level) {
    case LogLevel::Debug:
        return "debug";
    case LogLevel::Info:
        return "info";
    case LogLevel::Warning:
        return "warning";
    case LogLevel::Error:
        return "error";
    }
    return "?";
}

void setLogSink(LogSink sink) {
    std::lock_guard<std::mutex> lock(gLogMutex);
    gSink = std::move(sink);
}

void logMessage(LogLevel level, std::string_view message) {
    // One message, one line, whatever a file or the feed put into it.
    std::string line = escapeControlBytes(message);
    std::lock_guard<std::mutex> lock(gLogMutex);
    if (gSink) {
        gSink(level, line);
    } else {
        defaultSink(level, line);
    }
}

} // namespace cliphud
