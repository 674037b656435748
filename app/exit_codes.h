#pragma once
// The process exit codes every subcommand uses, and the errors that map onto them.

#include "render/printable.h"

#include <stdexcept>
#include <string>

namespace cliphud {

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;  // the machine or driver failed us
constexpr int kExitUsage = 2;    // the command line is wrong
constexpr int kExitBadInput = 3; // an input file is wrong

// A bad command line; the message says which argument and why. One line, as BadInputError: an
// argument quoted in it may hold control bytes (a shell's $'...').
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& message)
        : std::runtime_error(escapeControlBytes(message)) {}
};

// An input file that cannot be used; the message starts with the file's name. It is always
// one line: control bytes quoted from the file are escaped here, whoever built the message.
class BadInputError : public std::runtime_error {
public:
    explicit BadInputError(const std::string& message)
        : std::runtime_error(escapeControlBytes(message)) {}
};

// Writing an output failed (disk full, no permission); nothing partial is left behind.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace cliphud
