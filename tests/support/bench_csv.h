#pragma once
// Reading what a `cliphud bench` run wrote, for the bench tests: a CSV whose first column is a
// quoted configuration name (the rest plain cells) as rows by name; readFile for the rest.

#include "tests/support/read_file.h"

#include <map>
#include <string>
#include <vector>

namespace cliphud::test {

struct BenchCsv {
    std::vector<std::string> header;
    std::map<std::string, std::vector<std::string>> rows; // by name, the name its first cell
    // Row `name`'s cell under `column` as a number (a test failure when either is missing).
    double value(const std::string& name, const std::string& column) const;
};

BenchCsv readBenchCsv(const std::string& path);

} // namespace cliphud::test
