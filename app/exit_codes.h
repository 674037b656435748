#pragma once
// The process exit codes every subcommand uses, and the errors that map onto them.

#include <stdexcept>

namespace cliphud {

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;  // the machine or driver failed us
constexpr int kExitUsage = 2;    // the command line is wrong
constexpr int kExitBadInput = 3; // an input file is wrong

// A bad command line; the message says which argument and why.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An input file that cannot be used; the message starts with the file's name.
class BadInputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writing an output failed (disk full, no permission); nothing partial is left behind.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace cliphud
