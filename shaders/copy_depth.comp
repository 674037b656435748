#version 450 core
// Copies window depth (a depth texture or an R32F resolve) into an R32F history image.
#include "screen_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = COPY_DEPTH_IN) uniform sampler2D uDepth;
layout(binding = COPY_DEPTH_OUT, r32f) uniform writeonly image2D oDepth;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(oDepth)))) {
        return;
    }
    imageStore(oDepth, p, vec4(texelFetch(uDepth, p, 0).r));
}
