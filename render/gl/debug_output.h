#pragma once
// KHR_debug messages go to the log, and every GL error (from the debug callback or glGetError)
// is counted, so tests can fail on any GL error the renderer causes.

#include <string>

namespace cliphud::gl {

// Call once per context, with the context current. Returns false when the context has no
// debug output (then only glGetError is checked).
bool installDebugOutput();

// Errors seen since the last reset: debug-callback errors plus those drained by checkErrors().
int errorCount();
void resetErrorCount();

// Drains glGetError, logging each error with `where`; returns the number drained.
int checkErrors(const char* where);

// GL_RENDERER, GL_VERSION and GL_VENDOR of the current context, on one line.
std::string contextDescription();

} // namespace cliphud::gl
