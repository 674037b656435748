#include "app/io/file_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace cliphud {

bool readFileBytes(const std::filesystem::path& path, std::size_t maxBytes,
                   std::vector<unsigned char>& bytes, std::string& error) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        error = "is a directory, not a file";
        return false;
    }
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        error = std::string("cannot open: ") + std::strerror(errno);
        return false;
    }
    bytes.clear();
    unsigned char chunk[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, f)) > 0) {
        if (bytes.size() + n > maxBytes) {
            std::fclose(f);
            error = "is larger than " + std::to_string(maxBytes >> 20) + " MiB";
            return false;
        }
        bytes.insert(bytes.end(), chunk, chunk + n);
    }
    bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) {
        error = "read error";
        return false;
    }
    return true;
}

} // namespace cliphud
