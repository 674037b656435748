#include "app/io/png_file.h"

#include "app/exit_codes.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace cliphud {
namespace {

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    auto* p = static_cast<unsigned char*>(data);
    out->insert(out->end(), p, p + size);
}

} // namespace

void writePng(const std::filesystem::path& path, const Image& image) {
    std::vector<unsigned char> encoded;
    if (image.width <= 0 || image.height <= 0 ||
        !stbi_write_png_to_func(appendBytes, &encoded, image.width, image.height, 4,
                                image.pixels.data(), image.width * 4)) {
        throw OutputError(path.string() + ": cannot encode a " + std::to_string(image.width) + "x" +
                          std::to_string(image.height) + " PNG");
    }
    std::filesystem::path partial = path;
    partial += ".partial";
    std::FILE* f = std::fopen(partial.c_str(), "wb");
    if (f == nullptr) {
        throw OutputError(path.string() + ": cannot write: " + std::strerror(errno));
    }
    bool ok = std::fwrite(encoded.data(), 1, encoded.size(), f) == encoded.size();
    ok = (std::fflush(f) == 0) && ok;
    int savedErrno = errno;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
        std::remove(partial.c_str());
        throw OutputError(path.string() + ": cannot write: " + std::strerror(savedErrno));
    }
    std::error_code ec;
    std::filesystem::rename(partial, path, ec);
    if (ec) {
        std::remove(partial.c_str());
        throw OutputError(path.string() + ": cannot write: " + ec.message());
    }
}

Image readPng(const std::filesystem::path& path) {
    int w = 0;
    int h = 0;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) {
        throw BadInputError(path.string() + ": cannot read PNG: " + stbi_failure_reason());
    }
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.assign(data, data + std::size_t(w) * std::size_t(h) * 4);
    stbi_image_free(data);
    return image;
}

} // namespace cliphud
