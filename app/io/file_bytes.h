#pragma once
// Reading whole input files with a size cap, so a wrong path or a huge file fails fast and
// clearly instead of eating memory.

#include <filesystem>
#include <string>
#include <vector>

namespace cliphud {

// Reads `path` whole; false with `error` ("cannot open: No such file or directory") on failure.
bool readFileBytes(const std::filesystem::path& path, std::size_t maxBytes,
                   std::vector<unsigned char>& bytes, std::string& error);

} // namespace cliphud
