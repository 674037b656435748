#pragma once
// A file's bytes, for tests that compare outputs or read what a command wrote.

#include <string>

namespace cliphud::test {

// Every byte of `path` as it is on disk; empty when it cannot be read (the test's own
// expectations then say what was missing).
std::string readFile(const std::string& path);

} // namespace cliphud::test
