#version 450 core
// env-prefilter, step 2: one mip of the GGX-prefiltered radiance cubemap, roughness
// uRoughness, with n = v = r (the split-sum assumption; Karis 2013). Filtered importance
// sampling (Colbert & Krivanek, GPU Gems 3 ch. 20): each sample reads the source at the mip whose
// texels cover the sample's share of the lobe, so few samples give a smooth result. Roughness 0
// (mip 0) is the source itself, read at the level of this face's size.
#include "environment_interface.h"
#include "ibl_common.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(binding = IBL_IN) uniform samplerCube uSource;
layout(binding = IBL_OUT, rgba16f) uniform writeonly imageCube oCube;
uniform int uSize;         // this mip's texels per side
uniform int uSourceSize;   // the source's mip 0 texels per side
uniform float uRoughness;
uniform int uSamples;

float distributionGgxIbl(float nDotH, float alpha) {
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (IBL_PI * d * d);
}

void main() {
    ivec3 texel = ivec3(gl_GlobalInvocationID);
    if (texel.x >= uSize || texel.y >= uSize) {
        return;
    }
    vec3 n = cubeDirection(texel, uSize);
    if (uRoughness <= 0.0) {
        float lod = max(log2(float(uSourceSize) / float(uSize)), 0.0);
        imageStore(oCube, texel, vec4(textureLod(uSource, n, lod).rgb, 1.0));
        return;
    }
    float alpha = uRoughness * uRoughness;
    float texelSolidAngle = 4.0 * IBL_PI / (6.0 * float(uSourceSize) * float(uSourceSize));
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    uint count = uint(uSamples);
    for (uint i = 0u; i < count; ++i) {
        vec3 h = importanceSampleGgx(hammersley(i, count), alpha, n);
        float nDotH = max(dot(n, h), 0.0);
        vec3 l = 2.0 * nDotH * h - n;
        float nDotL = dot(n, l);
        if (nDotL <= 0.0) {
            continue;
        }
        // With n = v: pdf(l) = D(h) * nDotH / (4 vDotH) = D(h) / 4.
        float pdf = max(distributionGgxIbl(nDotH, alpha) * 0.25, 1e-6);
        float sampleSolidAngle = 1.0 / (float(count) * pdf);
        float lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle) + 1.0, 0.0);
        sum += textureLod(uSource, l, lod).rgb * nDotL;
        weight += nDotL;
    }
    imageStore(oCube, texel, vec4(sum / max(weight, 1e-6), 1.0));
}
