#include "app/io/hdr_file.h"

#include "app/exit_codes.h"
#include "app/io/file_bytes.h"

#include <stb_image.h>

#include <climits>
#include <cstdint>
#include <cmath>
#include <memory>
#include <string_view>

namespace cliphud {
namespace {

// Walks the run-length encoded scanlines as stb_image will decode them and returns what is wrong
// with them, or "" when stb_image can decode them. stb_image reads past the end as zeros and
// takes a zero count as a dump of no bytes, so a zero count or a scanline cut off inside its runs
// would make it loop forever. A row without the 2 2 header switches stb_image to flat texels,
// which cannot loop, so the walk ends there.
std::string runLengthProblem(const std::vector<unsigned char>& bytes, std::size_t pos, int width,
                             int height) {
    for (int row = 0; row < height; ++row) {
        if (pos + 4 > bytes.size() || bytes[pos] != 2 || bytes[pos + 1] != 2 ||
            (bytes[pos + 2] & 0x80) != 0) {
            return "";
        }
        if (((int(bytes[pos + 2]) << 8) | int(bytes[pos + 3])) != width) {
            return ""; // stb_image refuses the row itself
        }
        pos += 4;
        for (int channel = 0; channel < 4; ++channel) {
            for (int filled = 0; filled < width;) {
                if (pos >= bytes.size()) {
                    return "cut off inside scanline " + std::to_string(row);
                }
                const int count = bytes[pos++];
                const bool run = count > 128;
                const int length = run ? count - 128 : count;
                if (length == 0 || length > width - filled) {
                    return "broken run-length data in scanline " + std::to_string(row) +
                           " (a run of " + std::to_string(length) + " where " +
                           std::to_string(width - filled) + " texels are left)";
                }
                pos += run ? 1 : std::size_t(length);
                filled += length;
            }
        }
    }
    return "";
}

} // namespace

FloatImage decodeHdr(const std::vector<unsigned char>& bytes, const std::string& name) {
    if (bytes.empty()) {
        throw BadInputError(name + ": empty file (expected a Radiance .hdr image)");
    }
    if (bytes.size() > std::size_t(INT_MAX)) {
        throw BadInputError(name + ": file too large for an environment image");
    }
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int size = int(bytes.size());
    if (!stbi_is_hdr_from_memory(data, size)) {
        throw BadInputError(name + ": not a Radiance .hdr image (no #?RADIANCE or #?RGBE header)");
    }
    int width = 0;
    int height = 0;
    int channels = 0;
    if (!stbi_info_from_memory(data, size, &width, &height, &channels)) {
        throw BadInputError(name +
                            ": broken Radiance header (expected FORMAT=32-bit_rle_rgbe and a "
                            "-Y H +X W size line)");
    }
    // In 64 bits: stb_image hands back whatever the size line says, up to INT_MAX each.
    if (std::int64_t(width) != 2 * std::int64_t(height)) {
        throw BadInputError(name + ": " + std::to_string(width) + "x" + std::to_string(height) +
                            " is not an equirectangular panorama (width must be twice the "
                            "height)");
    }
    if (width < 8 || width > kMaxHdrWidth) {
        throw BadInputError(name + ": " + std::to_string(width) + "x" + std::to_string(height) +
                            " is outside the accepted sizes, 8x4 to " +
                            std::to_string(kMaxHdrWidth) + "x" + std::to_string(kMaxHdrWidth / 2));
    }
    // stb_image reads missing scanline bytes as zeros: a header alone would decode to a black
    // image of whatever size it claims. Every scanline takes at least 4 + 8 bytes per 127 texels
    // (run-length encoded: a row header and two bytes per run of each channel; flat ones take 4
    // a texel), so fewer bytes after the size line is a cut-off file.
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    // As stb_image reads it: the header ends at its first empty line, the size line follows.
    const std::size_t headerEnd = text.find("\n\n");
    const std::size_t dataStart =
        headerEnd == std::string_view::npos ? headerEnd : text.find('\n', headerEnd + 2);
    const std::size_t needed = std::size_t(height) * (4 + 8 * ((std::size_t(width) + 126) / 127));
    if (dataStart == std::string_view::npos || bytes.size() - dataStart - 1 < needed) {
        throw BadInputError(name + ": cut off (" + std::to_string(width) + "x" +
                            std::to_string(height) + " texels need at least " +
                            std::to_string(needed) + " bytes of scanlines)");
    }
    if (const std::string problem = runLengthProblem(bytes, dataStart + 1, width, height);
        !problem.empty()) {
        throw BadInputError(name + ": " + problem);
    }
    int w = 0;
    int h = 0;
    std::unique_ptr<float, void (*)(void*)> pixels(
        stbi_loadf_from_memory(data, size, &w, &h, &channels, 3), stbi_image_free);
    if (!pixels || w != width || h != height) {
        throw BadInputError(name + ": broken pixel data (the scanlines do not decode to " +
                            std::to_string(width) + "x" + std::to_string(height) + " texels)");
    }
    FloatImage image;
    image.name = name;
    image.width = width;
    image.height = height;
    const std::size_t count = std::size_t(width) * std::size_t(height) * 3;
    image.rgb.assign(pixels.get(), pixels.get() + count);
    for (std::size_t i = 0; i < count; ++i) {
        const float v = image.rgb[i];
        if (!std::isfinite(v) || v < 0.0f) {
            const std::size_t texel = i / 3;
            throw BadInputError(name + ": texel (" + std::to_string(texel % std::size_t(width)) +
                                ", " + std::to_string(texel / std::size_t(width)) + ") is " +
                                (std::isfinite(v) ? "negative" : "not finite"));
        }
    }
    return image;
}

FloatImage loadHdrFile(const std::string& path) {
    std::vector<unsigned char> bytes;
    std::string error;
    if (!readFileBytes(path, kMaxHdrFileBytes, bytes, error)) {
        throw BadInputError(path + ": " + error);
    }
    return decodeHdr(bytes, path);
}

} // namespace cliphud
