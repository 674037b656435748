#version 450 core
// Linear HDR to display: exposure, ACES filmic fit (Narkowicz 2015), sRGB transfer function.
#include "screen_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = TONEMAP_IN_HDR) uniform sampler2D uHdr;
layout(binding = TONEMAP_OUT_DISPLAY, rgba8) uniform writeonly image2D uOut;
uniform float uExposure;

vec3 acesFit(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 linearToSrgb(vec3 c) {
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(uOut)))) {
        return;
    }
    vec3 hdr = texelFetch(uHdr, p, 0).rgb * uExposure;
    // A NaN from upstream must not reach the screen as garbage: show it as black.
    if (any(isnan(hdr)) || any(isinf(hdr))) {
        hdr = vec3(0.0);
    }
    imageStore(uOut, p, vec4(linearToSrgb(acesFit(max(hdr, 0.0))), 1.0));
}
