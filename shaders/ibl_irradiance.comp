#version 450 core
// env-prefilter, irradiance as a small cubemap (env.irradiance=map): per texel, the cosine-
// weighted sum over every texel of a coarse level of the source (at most 16^2 a face), by solid
// angle, over pi. Exact for a uniform environment (the weights are normalised), and it keeps
// what nine SH coefficients smooth away (a small bright window, a sharp horizon).
#include "environment_interface.h"
#include "ibl_common.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(binding = IBL_IN) uniform samplerCube uSource;
layout(binding = IBL_OUT, rgba16f) uniform writeonly imageCube oCube;
uniform int uSize;       // output texels per side
uniform int uSourceSize; // texels per side of the source level read
uniform float uLod;

void main() {
    ivec3 texel = ivec3(gl_GlobalInvocationID);
    if (texel.x >= uSize || texel.y >= uSize) {
        return;
    }
    vec3 n = cubeDirection(texel, uSize);
    vec3 sum = vec3(0.0);
    float cosineWeight = 0.0;
    float sphere = 0.0;
    for (int face = 0; face < 6; ++face) {
        for (int y = 0; y < uSourceSize; ++y) {
            for (int x = 0; x < uSourceSize; ++x) {
                ivec3 s = ivec3(x, y, face);
                vec3 d = cubeDirection(s, uSourceSize);
                float w = cubeTexelWeight(s, uSourceSize);
                sphere += w;
                float c = dot(n, d);
                if (c > 0.0) {
                    sum += textureLod(uSource, d, uLod).rgb * (w * c);
                    cosineWeight += w * c;
                }
            }
        }
    }
    // sum * (4 pi / sphere) is the irradiance; over pi it is sum / (sphere / 4). For a uniform
    // environment of 1 that is cosineWeight * 4 / sphere, which is 1 up to the discretisation:
    // divide by that, so a uniform environment gives exactly 1.
    imageStore(oCube, texel, vec4(sum / max(cosineWeight, 1e-6), 1.0));
}
