#version 450 core
// The split-sum BRDF table (Karis 2013): for nDotV = (x + 0.5) / size and roughness
// (y + 0.5) / size, the scale A and bias B with which f0 * A + f90 * B is the directional albedo
// of GGX with height-correlated Smith visibility (brdf.glsl), integrated by importance sampling
// the half vector. Computed once per renderer; CPU reference: render/environment/brdf_reference.h.
#include "environment_interface.h"
#include "ibl_common.glsl"
#include "brdf.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = IBL_OUT, rg16f) uniform writeonly image2D oLut;
uniform int uSize;
uniform int uSamples;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= uSize || p.y >= uSize) {
        return;
    }
    float nDotV = (float(p.x) + 0.5) / float(uSize);
    float roughness = (float(p.y) + 0.5) / float(uSize);
    float alpha = roughness * roughness;
    vec3 v = vec3(sqrt(1.0 - nDotV * nDotV), 0.0, nDotV);
    vec3 n = vec3(0.0, 0.0, 1.0);
    float a = 0.0;
    float b = 0.0;
    uint count = uint(uSamples);
    for (uint i = 0u; i < count; ++i) {
        vec3 h = importanceSampleGgx(hammersley(i, count), alpha, n);
        float vDotH = dot(v, h);
        vec3 l = 2.0 * vDotH * h - v;
        float nDotL = l.z;
        float nDotH = max(h.z, 0.0);
        if (nDotL <= 0.0 || vDotH <= 0.0) {
            continue;
        }
        // f * nDotL / pdf with pdf = D nDotH / (4 vDotH): D cancels.
        float w = 4.0 * visibilitySmith(nDotV, nDotL, alpha) * nDotL * vDotH / nDotH;
        float fc = pow(1.0 - vDotH, 5.0);
        a += (1.0 - fc) * w;
        b += fc * w;
    }
    imageStore(oLut, p, vec4(a, b, 0.0, 0.0) / float(count));
}
