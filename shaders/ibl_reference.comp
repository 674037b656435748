#version 450 core
// `cliphud bench ibl`: the brute-force reference of what the prefilter approximates, and the
// prefiltered result looked up the way environment.glsl does, at the same directions. Its own
// code on purpose (only the cube-face convention comes from ibl_common.glsl), so an error in the
// prefilter's sampling cannot hide in both.
//
// Output (RGBA32F, width = 6 * uEvalSize^2 directions, one row per quantity):
//  * rows 0 .. uRoughnessCount - 1: radiance filtered by GGX at roughness 0 (row 0: the mirror,
//    the source itself) and (j - 0.5) / (count - 1) for j = 1.., between the mips of any count,
//    with n = v = r (the prefilter's assumption): the integral of L(l) D(h) nDotL over the
//    sphere over that of D(h) nDotL;
//  * row uRoughnessCount: irradiance / pi, the cosine-weighted mean of L over the hemisphere.
// REFERENCE: the integrals from uSamples stratified samples per direction (Hammersley, turned by
// a per-direction, per-uSeed offset), every one read from mip 0 of the unfiltered source cube,
// never from a coarser mip. Otherwise: the candidate's radiance cube at lod roughness *
// (uMipCount - 1), and its SH9 coefficients or irradiance map (uIrradiance, ENV_IRRADIANCE_*).
#include "environment_interface.h"
#include "ibl_common.glsl"
layout(local_size_x = 64, local_size_y = 1, local_size_z = 1) in;

layout(binding = 0) uniform samplerCube uSource;
layout(binding = 1) uniform samplerCube uRadiance;
layout(binding = 2) uniform samplerCube uIrradianceMap;
layout(binding = 3) uniform sampler2D uIrradianceSh;
layout(binding = 0, rgba32f) uniform writeonly image2D oResult;
uniform int uEvalSize;
uniform int uRoughnessCount;
uniform int uSamples;
uniform uint uSeed;
uniform float uMipCount;
uniform int uIrradiance;

const float PI_REF = 3.14159265358979;

uint hashUint(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

float vanDerCorput(uint bits) {
    return float(bitfieldReverse(bits)) * 2.3283064365386963e-10;
}

// Sample i of n in [0, 1)^2, shifted modulo 1 by this direction's offset (Cranley-Patterson),
// so neighbouring directions do not share one sample pattern.
vec2 stratified(uint i, uint n, vec2 offset) {
    return fract(vec2((float(i) + 0.5) / float(n), vanDerCorput(i)) + offset);
}

void frame(vec3 n, out vec3 tx, out vec3 ty) {
    vec3 a = abs(n.x) > 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    tx = normalize(a - n * dot(a, n));
    ty = cross(n, tx);
}

vec3 referenceSpecular(vec3 n, float roughness, vec2 offset) {
    float a = roughness * roughness;
    float a2 = a * a;
    vec3 tx, ty;
    frame(n, tx, ty);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    uint count = uint(uSamples);
    for (uint i = 0u; i < count; ++i) {
        vec2 u = stratified(i, count, offset);
        // The half vector by the inverse CDF of D(h) cos(theta_h) (GGX, Walter et al. 2007).
        float cos2 = (1.0 - u.x) / (1.0 + (a2 - 1.0) * u.x);
        float cosH = sqrt(cos2);
        float sinH = sqrt(max(0.0, 1.0 - cos2));
        float phi = 2.0 * PI_REF * u.y;
        vec3 h = tx * (sinH * cos(phi)) + ty * (sinH * sin(phi)) + n * cosH;
        vec3 l = reflect(-n, h);
        float nDotL = dot(n, l);
        if (nDotL <= 0.0) {
            continue;
        }
        // pdf(l) = D(h) cos(theta_h) / (4 vDotH) and vDotH = cos(theta_h) with v = n, so the
        // integrand D(h) nDotL over pdf(l) is 4 nDotL: weight each sample by nDotL.
        sum += textureLod(uSource, l, 0.0).rgb * nDotL;
        weight += nDotL;
    }
    return sum / max(weight, 1e-12);
}

vec3 referenceIrradiance(vec3 n, vec2 offset) {
    vec3 tx, ty;
    frame(n, tx, ty);
    vec3 sum = vec3(0.0);
    uint count = uint(uSamples);
    for (uint i = 0u; i < count; ++i) {
        vec2 u = stratified(i, count, offset);
        // Cosine-weighted (Malley): pdf = cos / pi, so irradiance / pi is the mean of L.
        float r = sqrt(u.x);
        float phi = 2.0 * PI_REF * u.y;
        vec3 l = tx * (r * cos(phi)) + ty * (r * sin(phi)) + n * sqrt(max(0.0, 1.0 - u.x));
        sum += textureLod(uSource, l, 0.0).rgb;
    }
    return sum / float(count);
}

vec3 candidateIrradiance(vec3 d) {
    if (uIrradiance == ENV_IRRADIANCE_MAP) {
        return textureLod(uIrradianceMap, d, 0.0).rgb;
    }
    vec3 e = texelFetch(uIrradianceSh, ivec2(0, 0), 0).rgb * 0.282095 +
             texelFetch(uIrradianceSh, ivec2(1, 0), 0).rgb * (0.488603 * d.y) +
             texelFetch(uIrradianceSh, ivec2(2, 0), 0).rgb * (0.488603 * d.z) +
             texelFetch(uIrradianceSh, ivec2(3, 0), 0).rgb * (0.488603 * d.x) +
             texelFetch(uIrradianceSh, ivec2(4, 0), 0).rgb * (1.092548 * d.x * d.y) +
             texelFetch(uIrradianceSh, ivec2(5, 0), 0).rgb * (1.092548 * d.y * d.z) +
             texelFetch(uIrradianceSh, ivec2(6, 0), 0).rgb * (0.315392 * (3.0 * d.z * d.z - 1.0)) +
             texelFetch(uIrradianceSh, ivec2(7, 0), 0).rgb * (1.092548 * d.x * d.z) +
             texelFetch(uIrradianceSh, ivec2(8, 0), 0).rgb * (0.546274 * (d.x * d.x - d.y * d.y));
    return max(e, vec3(0.0));
}

void main() {
    int index = int(gl_GlobalInvocationID.x);
    int row = int(gl_GlobalInvocationID.y);
    int perFace = uEvalSize * uEvalSize;
    if (index >= 6 * perFace || row > uRoughnessCount) {
        return;
    }
    ivec3 texel = ivec3(index % uEvalSize, (index / uEvalSize) % uEvalSize, index / perFace);
    vec3 n = cubeDirection(texel, uEvalSize);
    uint h = hashUint(uint(index) * 9781u + uint(row) * 6271u + uSeed * 26699u + 1u);
    vec2 offset = vec2(float(h & 0xffffu), float(h >> 16u)) / 65536.0;
    vec3 c;
    if (row < uRoughnessCount) {
        float roughness = row == 0 ? 0.0 : (float(row) - 0.5) / float(uRoughnessCount - 1);
#ifdef REFERENCE
        c = referenceSpecular(n, roughness, offset);
#else
        c = textureLod(uRadiance, n, roughness * (uMipCount - 1.0)).rgb;
#endif
    } else {
#ifdef REFERENCE
        c = referenceIrradiance(n, offset);
#else
        c = candidateIrradiance(n);
#endif
    }
    imageStore(oResult, ivec2(index, row), vec4(c, 1.0));
}
