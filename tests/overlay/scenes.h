#pragma once

// Hand-built matrices with exactly known entries, so hard-case expectations can be worked out
// on paper: with focal scales sx = sy = 1 and an identity view, world (X, Y, Z) has clip
// x = X, y = Y, w = -Z and NDC (X / -Z, Y / -Z).

#include "overlay/projection.h"

#include <glm/mat4x4.hpp>

namespace cliphud::test {

constexpr Viewport kFullHd{0.0f, 0.0f, 1920.0f, 1080.0f};

enum class Far { Finite, Infinite };

// Right-handed projection looking down -z for the given depth convention.
inline glm::mat4 perspective(DepthConvention depth, float sx, float sy, float n, float f,
                             Far far = Far::Finite) {
    glm::mat4 m(0.0f);
    m[0][0] = sx;
    m[1][1] = sy;
    m[2][3] = -1.0f;
    const bool infinite = far == Far::Infinite;
    switch (depth) {
    case DepthConvention::NegativeOneToOne:
        m[2][2] = infinite ? -1.0f : -(f + n) / (f - n);
        m[3][2] = infinite ? -2.0f * n : -2.0f * f * n / (f - n);
        break;
    case DepthConvention::ZeroToOne:
        m[2][2] = infinite ? -1.0f : -f / (f - n);
        m[3][2] = infinite ? -n : -f * n / (f - n);
        break;
    case DepthConvention::ReversedZeroToOne:
        m[2][2] = infinite ? 0.0f : n / (f - n);
        m[3][2] = infinite ? n : f * n / (f - n);
        break;
    }
    return m;
}

// The default hard-case camera: OpenGL depth, unit focal scales, near 0.1, far 100.
inline glm::mat4 glUnit() {
    return perspective(DepthConvention::NegativeOneToOne, 1, 1, 0.1f, 100);
}

} // namespace cliphud::test
