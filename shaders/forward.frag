#version 450 core
// Forward pass: glTF metallic-roughness (GGX, height-correlated Smith, Schlick) with all five
// textures, KHR_texture_transform, alpha mask/blend, punctual lights (KHR_lights_punctual, punctual_lights.glsl) and
// image-based lighting (environment.glsl), with the material extensions' lobes where a material
// has them (material_lobes.glsl: clearcoat, sheen, specular, specular-glossiness; transmission.glsl:
// glass). Writes linear HDR radiance, and for the screen-space passes the view-space normal
// (octahedral), the roughness (2.0 marks a pixel that must not reflect) and the weight of its
// environment specular.
in vec3 vWorldPos;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv0;
in vec2 vUv1;
in vec4 vColour; // COLOR_0, white without one

uniform int uLightCount; // lights in the punctual_lights.glsl buffer

uniform vec3 uEye;
// Orthographic: every view ray is parallel, so the direction toward the eye is uTowardEye at
// every pixel, not the direction to uEye.
uniform bool uOrthographic;
uniform vec3 uTowardEye;
uniform mat4 uView;

uniform vec4 uBaseColour;
uniform float uMetallic;
uniform float uRoughness;
uniform float uIor; // KHR_materials_ior: the dielectric F0 is ((ior - 1) / (ior + 1))^2
uniform vec3 uEmissive;
uniform float uNormalScale;
uniform float uOcclusionStrength;
uniform int uAlphaMode; // 0 opaque, 1 mask, 2 blend
uniform float uAlphaCutoff;
uniform float uReflective; // 1: may reflect (SSR), 0: never
uniform bool uHasTangents;
// Points and lines without normals (glTF 3.9.2): base colour + emissive, no light, no reflection;
// KHR_materials_unlit materials too (the forward pass gives them no emissive).
uniform bool uUnlit;
// SSR is on: reflective pixels leave their environment specular out of the colour and write its
// weight instead, and the SSR composite adds the reflection (or the environment where rays miss).
uniform bool uDeferReflections;
// Deferred shading: pixels with only the base lobes leave the punctual lights to
// deferred_lighting.comp and write their surface data instead.
uniform bool uDeferDirect;

#include "forward_interface.h"
// Texture slots (forward_interface.h): unit N is element N.
layout(binding = 0) uniform sampler2D uTextures[FORWARD_SLOTS];
uniform bool uHasTexture[FORWARD_SLOTS];
uniform int uTexCoord[FORWARD_SLOTS];
uniform mat3 uTexTransform[FORWARD_SLOTS];

layout(location = 0) out vec4 oColour;
layout(location = 1) out vec4 oNormalRoughness;
// Only attached in frames where SSR runs: the chroma of the specular weight (see the end).
layout(location = 2) out vec4 oSpecularChroma;
// Only attached in frames with deferred shading: what deferred_lighting.comp lights a pixel
// from. Base colour (sRGB target) and metallic; the geometric normal (view space, octahedral),
// the roughness (0: the pixel is lit already) and the dielectric F0; the view depth.
layout(location = 3) out vec4 oSurfaceBase;
layout(location = 4) out vec4 oSurfaceShape;
// The view depth (metres in front of the eye) in 32 bits: a position rebuilt from the window
// depth instead is centimetres off with a near plane of 1e-4 m, which shadow lookups see.
layout(location = 5) out float oSurfaceDepth;

#include "brdf.glsl"
#include "environment.glsl"
#include "punctual_lights.glsl"
#include "shadows.glsl"
#include "light_clusters.glsl"

vec2 texUv(int slot) {
    vec2 uv = uTexCoord[slot] == 1 ? vUv1 : vUv0;
    return (uTexTransform[slot] * vec3(uv, 1.0)).xy;
}

vec4 sampleSlot(int slot, vec4 fallback) {
    return uHasTexture[slot] ? texture(uTextures[slot], texUv(slot)) : fallback;
}

// KHR_materials_transmission (glass); it samples its textures through sampleSlot.
#include "transmission.glsl"

vec3 geometricNormal() {
    vec3 n = normalize(vNormal);
    return gl_FrontFacing ? n : -n;
}

// `n` turned by the tangent-space normal map in `slot` (the base's, or the clear coat's).
vec3 mappedNormal(vec3 n, int slot, float scale) {
    // Without tangents there is no tangent frame to read a normal map in. The glTF import
    // generates MikkTSpace tangents for every normal-mapped triangle primitive that has none,
    // so this leaves out only points, lines and scenes built in code without tangents.
    if (!uHasTexture[slot] || !uHasTangents) {
        return n;
    }
    vec3 t = normalize(vTangent.xyz);
    vec3 b = cross(n, t) * vTangent.w;
    vec3 m = texture(uTextures[slot], texUv(slot)).xyz * 2.0 - 1.0;
    m.xy *= scale;
    vec3 result = mat3(t, b, n) * m;
    float len = length(result);
    return len > 1e-6 ? result / len : n;
}

#include "material_lobes.glsl"

// A world-space normal in view space, octahedral-encoded (Cigolle et al. 2014): two channels,
// leaving room for the roughness and the weight beside it.
vec2 octView(vec3 n) {
    vec3 vn = normalize(mat3(uView) * n);
    vn /= abs(vn.x) + abs(vn.y) + abs(vn.z);
    return vn.z >= 0.0 ? vn.xy
                       : (1.0 - abs(vn.yx)) * vec2(vn.x >= 0.0 ? 1.0 : -1.0, vn.y >= 0.0 ? 1.0 : -1.0);
}

void main() {
    vec4 base = uBaseColour * vColour * sampleSlot(FORWARD_SLOT_BASE_COLOUR, vec4(1.0));
    if (uAlphaMode == 1 && base.a < uAlphaCutoff) {
        discard;
    }
    vec4 mr = sampleSlot(FORWARD_SLOT_METALLIC_ROUGHNESS, vec4(1.0));
    float roughness = clamp(uRoughness * mr.g, 0.045, 1.0);
    float metallic = clamp(uMetallic * mr.b, 0.0, 1.0);
    vec4 specularGloss = vec4(0.0);
    if (uSpecularGlossiness) {
        specularGloss = specularGlossiness();
        roughness = clamp(1.0 - specularGloss.a, 0.045, 1.0);
        metallic = 0.0;
    }
    float occlusion = mix(1.0, sampleSlot(FORWARD_SLOT_OCCLUSION, vec4(1.0)).r, uOcclusionStrength);
    vec3 emissive = uEmissive * sampleSlot(FORWARD_SLOT_EMISSIVE, vec4(1.0)).rgb;
    float outAlpha = uAlphaMode == 2 ? base.a : 1.0;
    if (uUnlit) {
        oColour = vec4(base.rgb + emissive, outAlpha);
        // What the target is cleared to: no normal worth a ray, roughness 2 (never reflects).
        oNormalRoughness = vec4(0.0, 0.0, 2.0, 0.0);
        oSurfaceShape = vec4(0.0); // lit already
        return;
    }

    vec3 n = mappedNormal(geometricNormal(), FORWARD_SLOT_NORMAL, uNormalScale);
    vec3 v = uOrthographic ? uTowardEye : normalize(uEye - vWorldPos);
    float nDotV = max(dot(n, v), 1e-4);
    float alpha = roughness * roughness;
    float dielectricF0 = pow((uIor - 1.0) / (uIor + 1.0), 2.0);
    vec3 f0 = mix(vec3(dielectricF0), base.rgb, metallic);
    float transmission = transmissionFactor(); // what of the diffuse is let through instead
    vec3 diffuseColour = (1.0 - metallic) * (1.0 - transmission) * base.rgb;
    vec3 f90 = vec3(1.0);
    if (uSpecularGlossiness) {
        f0 = specularGloss.rgb;
        diffuseColour = base.rgb * (1.0 - max3(f0)) * (1.0 - transmission);
    } else if (uSpecularLayer) {
        specularLayer(dielectricF0, base.rgb, metallic, f0, f90);
    }
    bool layered = uClearcoat > 0.0 || uSheen;
    ClearcoatLayer coat;
    if (uClearcoat > 0.0) {
        coat = clearcoatLayer(geometricNormal(), v);
    }
    SheenLayer sheen;
    if (uSheen) {
        sheen = sheenLayer(nDotV);
    }

    // Deferred shading lights this pixel later (deferred_lighting.comp) when the base lobes are
    // all it has: no layer, no F0 of its own, opaque. Its surface data goes out instead.
    bool deferDirect = uDeferDirect && !layered && !uSpecularGlossiness && !uSpecularLayer &&
                       transmission <= 0.0 && uAlphaMode != 2;
    oSurfaceBase = vec4(base.rgb, metallic);
    oSurfaceShape = vec4(octView(geometricNormal()), deferDirect ? roughness : 0.0, dielectricF0);
    oSurfaceDepth = -(uView * vec4(vWorldPos, 1.0)).z;
    vec3 direct = vec3(0.0);
    // Every light, or only the directional ones and those of this pixel's cluster.
    LightLoop lights = deferDirect ? LightLoop(0, 0, 0)
                                   : lightLoop(gl_FragCoord.xy, -(uView * vec4(vWorldPos, 1.0)).z);
    for (int k = 0; k < lights.count; ++k) {
        int i = lightLoopIndex(lights, k);
        vec3 l;
        vec3 radiance;
        if (!lightIncidence(i, vWorldPos, l, radiance)) {
            continue;
        }
        radiance *= lightShadow(int(uLights[i].cone.z), vWorldPos, geometricNormal());
        float nDotL = max(dot(n, l), 0.0);
        if (nDotL <= 0.0) {
            continue;
        }
        float nDotH;
        vec3 lit = baseLobes(n, v, l, nDotV, nDotL, alpha, f0, f90, diffuseColour, nDotH) *
                   radiance * nDotL;
        if (layered) {
            if (uSheen) {
                lit = lit * sheenScaling(sheen, nDotL) +
                      sheenDirect(sheen, nDotL, nDotV, nDotH) * radiance * nDotL;
            }
            if (uClearcoat > 0.0) {
                lit = lit * coat.attenuation + clearcoatDirect(coat, v, l) * radiance;
            }
        }
        direct += lit;
    }

    vec3 reflected = reflect(-v, n);
    // Image-based lighting: what the specular lobe reflects of the environment the diffuse lobe
    // does not get (energy conserving: white in a white environment stays white).
    vec3 environmentReflectance = environmentSpecularWeight(f0, f90, nDotV, roughness);
    vec3 specularWeight = environmentReflectance * occlusion;
    bool deferred = uDeferReflections && uReflective > 0.5 && uAlphaMode != 2;
    vec3 ambient = diffuseColour * (1.0 - environmentReflectance) * environmentDiffuse(n) *
                       occlusion +
                   (deferred ? vec3(0.0) : specularWeight * environmentSpecular(reflected, roughness));
    // The layers dim what lies under them, the reflection SSR adds for the base included.
    if (uSheen) {
        ambient = ambient * sheen.scaleV + sheenEnvironment(sheen, n, v, nDotV) * occlusion;
        specularWeight *= sheen.scaleV;
    }
    if (uClearcoat > 0.0) {
        ambient = ambient * coat.attenuation + clearcoatEnvironment(coat, v) * occlusion;
        specularWeight *= coat.attenuation;
        emissive *= coat.attenuation;
    }

    oColour = vec4(direct + ambient + emissive, outAlpha);
    if (transmission > 0.0) {
        oColour = transmissionOutput(oColour.rgb, outAlpha, transmission * (1.0 - metallic), n, v,
                                     roughness, base.rgb, environmentReflectance);
    }
    vec2 oct = octView(n);
    // The weight SSR's composite multiplies the reflection by is a colour (a gold or tinted F0),
    // split in two: its largest component in the 16-bit float alpha here and its chroma (the
    // weight over that component, in [0, 1]) in a 10-bit unorm target. A grey dielectric's
    // chroma is exactly 1, so its weight keeps full half-float precision, and a coloured one is
    // off by at most 1/2046 of its largest component (see ssr_colour_test).
    float weightMax = max(max(specularWeight.r, specularWeight.g), specularWeight.b);
    oNormalRoughness = vec4(oct, deferred ? roughness : 2.0, weightMax);
    oSpecularChroma = vec4(weightMax > 0.0 ? specularWeight / weightMax : vec3(1.0), 1.0);
}
