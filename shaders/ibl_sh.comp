#version 450 core
// env-prefilter, irradiance as spherical harmonics: the source (at a level of at most 64^2 a
// face) projected onto the 9 real SH basis functions of order 2, weighted by each texel's solid
// angle (normalised so the sphere sums to exactly 4 pi: a uniform environment stays uniform),
// then convolved with the clamped cosine (Ramamoorthi & Hanrahan 2001) and divided by pi. One
// work group; texel k of the 9x1 output holds coefficient k, so irradiance / pi at n is
// sum_k c_k Y_k(n) (environment.glsl).
#include "environment_interface.h"
#include "ibl_common.glsl"
layout(local_size_x = 64) in;

layout(binding = IBL_IN) uniform samplerCube uSource;
layout(binding = IBL_OUT, rgba32f) uniform writeonly image2D oCoefficients;
uniform int uSize; // texels per side of the level read
uniform float uLod;

shared vec3 sSum[64][9];
shared float sWeight[64];

void basis(vec3 d, out float y[9]) {
    y[0] = 0.282095;
    y[1] = 0.488603 * d.y;
    y[2] = 0.488603 * d.z;
    y[3] = 0.488603 * d.x;
    y[4] = 1.092548 * d.x * d.y;
    y[5] = 1.092548 * d.y * d.z;
    y[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
    y[7] = 1.092548 * d.x * d.z;
    y[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}

void main() {
    uint t = gl_LocalInvocationIndex;
    vec3 sum[9];
    for (int k = 0; k < 9; ++k) {
        sum[k] = vec3(0.0);
    }
    float weight = 0.0;
    int total = uSize * uSize * 6;
    for (int i = int(t); i < total; i += 64) {
        ivec3 texel = ivec3(i % uSize, (i / uSize) % uSize, i / (uSize * uSize));
        vec3 d = cubeDirection(texel, uSize);
        float w = cubeTexelWeight(texel, uSize);
        vec3 c = textureLod(uSource, d, uLod).rgb * w;
        float y[9];
        basis(d, y);
        for (int k = 0; k < 9; ++k) {
            sum[k] += c * y[k];
        }
        weight += w;
    }
    for (int k = 0; k < 9; ++k) {
        sSum[t][k] = sum[k];
    }
    sWeight[t] = weight;
    barrier();
    for (uint stride = 32u; stride > 0u; stride >>= 1u) {
        if (t < stride) {
            for (int k = 0; k < 9; ++k) {
                sSum[t][k] += sSum[t + stride][k];
            }
            sWeight[t] += sWeight[t + stride];
        }
        barrier();
    }
    if (t < 9u) {
        // Cosine lobe per band (pi, 2pi/3, pi/4), over pi.
        float band = t == 0u ? 1.0 : t < 4u ? 2.0 / 3.0 : 0.25;
        vec3 c = sSum[0][t] * (4.0 * IBL_PI / sWeight[0]) * band;
        imageStore(oCoefficients, ivec2(int(t), 0), vec4(c, 1.0));
    }
}
