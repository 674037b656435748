// The light that reaches a surface from its surroundings, apart from the scene's own lights:
// what the forward pass adds for diffuse and specular reflection of the environment, and what
// the SSR composite shows where a ray misses. Every shader that shades with the environment
// includes this one file, so they agree.
//
// Image-based lighting (render/environment/): the environment prefiltered once into a GGX
// radiance cubemap (roughness = lod / (mips - 1)), diffuse irradiance (SH9 or a small cubemap)
// and the split-sum BRDF table, bound to the ENV_UNIT_* units. Rotation and intensity are
// applied here, at lookup. Without an environment (env.source=none) both lookups are zero.
#include "environment_interface.h"

layout(binding = ENV_UNIT_RADIANCE) uniform samplerCube uEnvRadiance;
layout(binding = ENV_UNIT_IRRADIANCE_MAP) uniform samplerCube uEnvIrradianceMap;
layout(binding = ENV_UNIT_IRRADIANCE_SH) uniform sampler2D uEnvIrradianceSh; // 9x1 coefficients
layout(binding = ENV_UNIT_BRDF_LUT) uniform sampler2D uEnvBrdfLut;
uniform int uEnvIrradiance;  // ENV_IRRADIANCE_*; NONE: no environment
uniform mat3 uEnvRotation;   // world direction to the environment's own (env.rotation undone)
uniform float uEnvIntensity; // env.intensity
uniform float uEnvMipCount;  // mips of uEnvRadiance

// Diffuse light arriving round normal n, already divided by pi (times albedo gives radiance).
vec3 environmentDiffuse(vec3 n) {
    vec3 d = uEnvRotation * n;
    if (uEnvIrradiance == ENV_IRRADIANCE_MAP) {
        return textureLod(uEnvIrradianceMap, d, 0.0).rgb * uEnvIntensity;
    }
    if (uEnvIrradiance != ENV_IRRADIANCE_SH) {
        return vec3(0.0);
    }
    // Texel k holds coefficient k, the cosine convolution and 1 / pi already applied.
    vec3 e = texelFetch(uEnvIrradianceSh, ivec2(0, 0), 0).rgb * 0.282095 +
             texelFetch(uEnvIrradianceSh, ivec2(1, 0), 0).rgb * (0.488603 * d.y) +
             texelFetch(uEnvIrradianceSh, ivec2(2, 0), 0).rgb * (0.488603 * d.z) +
             texelFetch(uEnvIrradianceSh, ivec2(3, 0), 0).rgb * (0.488603 * d.x) +
             texelFetch(uEnvIrradianceSh, ivec2(4, 0), 0).rgb * (1.092548 * d.x * d.y) +
             texelFetch(uEnvIrradianceSh, ivec2(5, 0), 0).rgb * (1.092548 * d.y * d.z) +
             texelFetch(uEnvIrradianceSh, ivec2(6, 0), 0).rgb * (0.315392 * (3.0 * d.z * d.z - 1.0)) +
             texelFetch(uEnvIrradianceSh, ivec2(7, 0), 0).rgb * (1.092548 * d.x * d.z) +
             texelFetch(uEnvIrradianceSh, ivec2(8, 0), 0).rgb * (0.546274 * (d.x * d.x - d.y * d.y));
    return max(e, vec3(0.0)) * uEnvIntensity; // order 2 rings below zero behind a bright light
}

// Light arriving along the reflected direction r for a surface of this roughness: the
// prefiltered radiance at lod roughness * (mips - 1).
vec3 environmentSpecular(vec3 r, float roughness) {
    if (uEnvIrradiance == ENV_IRRADIANCE_NONE) {
        return vec3(0.0);
    }
    float lod = clamp(roughness, 0.0, 1.0) * (uEnvMipCount - 1.0);
    return textureLod(uEnvRadiance, uEnvRotation * r, lod).rgb * uEnvIntensity;
}

// The share of environmentSpecular a surface of this F0 and F90 reflects toward the eye: the
// split sum f0 * A + f90 * B from the BRDF table, plus the energy single scattering loses on
// rough surfaces (Fdez-Aguera 2019), so a white metal in a white environment reflects all of it
// (the furnace test). The diffuse lobe gets 1 minus this (forward.frag).
vec3 environmentSpecularWeight(vec3 f0, vec3 f90, float nDotV, float roughness) {
    vec2 ab = textureLod(uEnvBrdfLut, vec2(clamp(nDotV, 0.0, 1.0), clamp(roughness, 0.0, 1.0)),
                         0.0).rg;
    vec3 singleScatter = f0 * ab.x + f90 * ab.y;
    float albedo = ab.x + ab.y;
    float lost = 1.0 - albedo;
    vec3 averageFresnel = f0 + (1.0 - f0) / 21.0;
    vec3 multiScatter = singleScatter * averageFresnel / (1.0 - lost * averageFresnel);
    return singleScatter + multiScatter * lost;
}

vec3 environmentSpecularWeight(vec3 f0, float nDotV, float roughness) {
    return environmentSpecularWeight(f0, vec3(1.0), nDotV, roughness);
}
