#include "tests/support/bench_csv.h"

#include "tests/support/read_file.h"

#include <gtest/gtest.h>

#include <sstream>

namespace cliphud::test {

BenchCsv readBenchCsv(const std::string& path) {
    BenchCsv csv;
    std::istringstream in(readFile(path));
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string name;
        std::size_t pos = 0;
        if (!first) {
            const std::size_t close = line.find('"', 1);
            if (line.empty() || line[0] != '"' || close == std::string::npos) {
                ADD_FAILURE() << path << ": a row without a quoted name: " << line;
                continue;
            }
            name = line.substr(1, close - 1);
            pos = close + 2;
            cells.push_back(name);
        }
        std::istringstream rest(line.substr(std::min(pos, line.size())));
        for (std::string cell; std::getline(rest, cell, ',');) {
            cells.push_back(cell);
        }
        if (first) {
            csv.header = cells;
            first = false;
        } else {
            csv.rows[name] = cells;
        }
    }
    return csv;
}

double BenchCsv::value(const std::string& name, const std::string& column) const {
    auto row = rows.find(name);
    if (row == rows.end()) {
        ADD_FAILURE() << "no row " << name;
        return 0.0;
    }
    for (std::size_t i = 0; i < header.size() && i < row->second.size(); ++i) {
        if (header[i] == column) {
            return std::stod(row->second[i]);
        }
    }
    ADD_FAILURE() << "no column " << column;
    return 0.0;
}

} // namespace cliphud::test
