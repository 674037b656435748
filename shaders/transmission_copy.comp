#version 450 core
// transmission-copy: the opaque scene's HDR colour with its mip chain, for the transmissive
// draws to refract (transmission.glsl). One dispatch per level: level 0 is the forward colour
// (its samples averaged when multisampled), each level above it the average of the 2x2 texels
// below; where the level below is odd, its last row or column joins the last texel's average,
// so no texel is left out and a blurred level keeps the whole picture.
#include "screen_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;

#ifdef MULTISAMPLED
layout(binding = TRANSMISSION_COPY_IN) uniform sampler2DMS uSource;
uniform int uSamples;
#else
layout(binding = TRANSMISSION_COPY_IN) uniform sampler2D uSource; // the colour, or the chain
#endif
uniform int uSourceLevel;  // -1: copy level 0 of the colour; else the level read
uniform ivec2 uSourceSize; // that level's size
layout(binding = TRANSMISSION_COPY_OUT, rgba16f) uniform writeonly image2D oLevel;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(oLevel);
    if (any(greaterThanEqual(p, size))) {
        return;
    }
#ifdef MULTISAMPLED
    vec3 sum = vec3(0.0);
    for (int s = 0; s < uSamples; ++s) {
        sum += texelFetch(uSource, p, s).rgb;
    }
    imageStore(oLevel, p, vec4(sum / float(max(uSamples, 1)), 1.0));
#else
    if (uSourceLevel < 0) {
        imageStore(oLevel, p, vec4(texelFetch(uSource, p, 0).rgb, 1.0));
        return;
    }
    ivec2 extent = ivec2(2);
    for (int axis = 0; axis < 2; ++axis) {
        if ((uSourceSize[axis] & 1) == 1 && p[axis] == size[axis] - 1 && uSourceSize[axis] > 1) {
            extent[axis] = 3;
        }
    }
    vec3 sum = vec3(0.0);
    for (int j = 0; j < extent.y; ++j) {
        for (int i = 0; i < extent.x; ++i) {
            ivec2 q = min(p * 2 + ivec2(i, j), uSourceSize - 1);
            sum += texelFetch(uSource, q, uSourceLevel).rgb;
        }
    }
    imageStore(oLevel, p, vec4(sum / float(extent.x * extent.y), 1.0));
#endif
}
