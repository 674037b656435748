#pragma once
// Runs the cliphud executable (or any shell command) from a test and captures what it printed.

#include <string>

namespace cliphud::test {

struct CommandResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// `command` is run by /bin/sh; stdout and stderr are captured separately.
CommandResult runShell(const std::string& command);

// The cliphud binary under test with `args` appended (already shell-quoted by the caller).
CommandResult runCliphud(const std::string& args, const std::string& envPrefix = "");

// A fresh empty folder under the test output folder.
std::string freshDir(const std::string& name);

} // namespace cliphud::test
