#include "tests/support/read_file.h"

#include <fstream>
#include <sstream>

namespace cliphud::test {

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

} // namespace cliphud::test
