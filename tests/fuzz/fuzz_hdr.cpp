// Fuzz target: environment images (--env FILE.hdr) through decodeHdr. A rejected file must give
// one line of BadInputError; an accepted one must be a 2:1 panorama within the size budget whose
// every texel is finite and not negative, as the prefilter expects.

#include "app/exit_codes.h"
#include "app/io/hdr_file.h"
#include "tests/fuzz/fuzz_check.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<unsigned char> bytes(data, data + size);
    cliphud::FloatImage image;
    try {
        image = cliphud::decodeHdr(bytes, "fuzz.hdr");
    } catch (const cliphud::BadInputError& e) {
        cliphud::fuzz::requireOneLine(e.what());
        return 0;
    }
    if (image.width != 2 * image.height || image.width < 8 || image.width > cliphud::kMaxHdrWidth ||
        image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3) {
        std::fprintf(stderr, "fuzz: accepted an image of %dx%d\n", image.width, image.height);
        std::abort();
    }
    for (float v : image.rgb) {
        if (!std::isfinite(v) || v < 0.0f) {
            std::fprintf(stderr, "fuzz: accepted a texel of %g\n", double(v));
            std::abort();
        }
    }
    return 0;
}
