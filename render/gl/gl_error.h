#pragma once
// A GL failure the renderer cannot work around (shader compile error, incomplete framebuffer).
// Thrown, caught by app/ and reported as a runtime failure (exit code 1).

#include <stdexcept>

namespace cliphud::gl {

class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace cliphud::gl
