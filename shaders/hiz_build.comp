#version 450 core
// One level of the closest-depth pyramid for Hi-Z tracing: each texel holds the smallest
// (closest) window depth of the texels it covers one level down. Odd sizes fold the extra row
// or column in, so no texel is ever skipped and a cell's minimum is never too far.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D uSource; // level 0: the depth buffer; else the pyramid
layout(binding = 0, r32f) uniform writeonly image2D oLevel;
uniform int uSourceLevel; // -1: copy the depth buffer into level 0

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(oLevel);
    if (any(greaterThanEqual(p, size))) {
        return;
    }
    if (uSourceLevel < 0) {
        imageStore(oLevel, p, vec4(texelFetch(uSource, p, 0).r));
        return;
    }
    ivec2 src = textureSize(uSource, uSourceLevel);
    ivec2 base = p * 2;
    // Cover 3 texels on an axis when the source is odd and this is the last texel.
    ivec2 extent = ivec2(2);
    for (int axis = 0; axis < 2; ++axis) {
        if ((src[axis] & 1) == 1 && base[axis] + 2 >= src[axis] - 1) {
            extent[axis] = 3;
        }
    }
    float m = 1.0;
    for (int y = 0; y < extent.y; ++y) {
        for (int x = 0; x < extent.x; ++x) {
            ivec2 q = min(base + ivec2(x, y), src - 1);
            m = min(m, texelFetch(uSource, q, uSourceLevel).r);
        }
    }
    imageStore(oLevel, p, vec4(m));
}
