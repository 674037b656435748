// The glTF material extensions' lobes over forward.frag's metallic-roughness base:
// KHR_materials_clearcoat (a second GGX lobe, F0 0.04, on its own normal), KHR_materials_sheen
// (Charlie distribution, Neubelt visibility), KHR_materials_specular (the dielectric F0 and F90)
// and KHR_materials_pbrSpecularGlossiness (F0 from the specular colour). Each is off by a uniform
// the forward pass sets per material, so a material without them runs none of this.
// Environment light comes through environment.glsl only, so the lobes light up with whatever
// environment that file gives.
//
// Needs from the includer: uTextures, sampleSlot(slot, fallback) and
// mappedNormal(n, slot, scale) (forward.frag).
#include "brdf.glsl"
#include "environment.glsl"
#include "forward_interface.h"
#include "sheen_albedo_interface.h"

uniform float uClearcoat; // KHR_materials_clearcoat factor; 0: no layer
uniform float uClearcoatRoughness;
uniform float uClearcoatNormalScale;
uniform bool uSpecularLayer; // KHR_materials_specular
uniform float uSpecularFactor;
uniform vec3 uSpecularColour;
uniform bool uSheen; // KHR_materials_sheen
uniform vec3 uSheenColour;
uniform float uSheenRoughness;
uniform bool uSpecularGlossiness; // KHR_materials_pbrSpecularGlossiness
uniform vec3 uSpecularGlossinessSpecular;
uniform float uGlossiness;

float max3(vec3 c) {
    return max(c.r, max(c.g, c.b));
}

// --- KHR_materials_specular --------------------------------------------------------------------

// The extension's dielectric F0 and F90: min(F0(ior) x colour, 1) x factor and factor, mixed with
// the metal's base colour and 1 by metallic.
void specularLayer(float dielectricF0, vec3 baseColour, float metallic, out vec3 f0,
                   out vec3 f90) {
    float weight = uSpecularFactor * sampleSlot(FORWARD_SLOT_SPECULAR, vec4(1.0)).a;
    vec3 colour = uSpecularColour * sampleSlot(FORWARD_SLOT_SPECULAR_COLOUR, vec4(1.0)).rgb;
    vec3 dielectric = min(vec3(dielectricF0) * colour, vec3(1.0)) * weight;
    f0 = mix(dielectric, baseColour, metallic);
    f90 = mix(vec3(weight), vec3(1.0), metallic);
}

// --- KHR_materials_pbrSpecularGlossiness -------------------------------------------------------

// specularGlossinessTexture: specular colour (sRGB, RGB) and glossiness (A), in the slot of
// KHR_materials_specular's colour texture, which a specular-glossiness material never has.
vec4 specularGlossiness() {
    vec4 sg = sampleSlot(FORWARD_SLOT_SPECULAR_COLOUR, vec4(1.0));
    return vec4(uSpecularGlossinessSpecular * sg.rgb, uGlossiness * sg.a);
}

// --- KHR_materials_clearcoat -------------------------------------------------------------------

struct ClearcoatLayer {
    float weight; // factor x texture (R)
    float alpha;  // roughness squared
    float roughness;
    vec3 n;
    float nDotV;
    float attenuation; // of everything under the layer: 1 - weight x Fresnel(n.v)
};

// `geometric`: the interpolated normal, front-facing, before the base's normal map.
ClearcoatLayer clearcoatLayer(vec3 geometric, vec3 v) {
    ClearcoatLayer c;
    c.weight = uClearcoat * sampleSlot(FORWARD_SLOT_CLEARCOAT, vec4(1.0)).r;
    c.roughness = clamp(uClearcoatRoughness * sampleSlot(FORWARD_SLOT_CLEARCOAT_ROUGHNESS,
                                                         vec4(1.0)).g,
                        0.045, 1.0);
    c.alpha = c.roughness * c.roughness;
    c.n = mappedNormal(geometric, FORWARD_SLOT_CLEARCOAT_NORMAL, uClearcoatNormalScale);
    c.nDotV = max(dot(c.n, v), 1e-4);
    float fresnel = fresnelSchlick(vec3(0.04), vec3(1.0), c.nDotV).x;
    c.attenuation = 1.0 - c.weight * fresnel;
    return c;
}

// The layer's reflection of one light of unit radiance from l, cosine included.
vec3 clearcoatDirect(ClearcoatLayer c, vec3 v, vec3 l) {
    float nDotL = max(dot(c.n, l), 0.0);
    if (nDotL <= 0.0) {
        return vec3(0.0);
    }
    vec3 h = normalize(v + l);
    float nDotH = max(dot(c.n, h), 0.0);
    float layer = distributionGgx(nDotH, c.alpha) * visibilitySmith(c.nDotV, nDotL, c.alpha);
    return vec3((1.0 - c.attenuation) * layer * nDotL);
}

vec3 clearcoatEnvironment(ClearcoatLayer c, vec3 v) {
    vec3 r = reflect(-v, c.n);
    return c.weight * environmentSpecularWeight(vec3(0.04), c.nDotV, c.roughness) *
           environmentSpecular(r, c.roughness);
}

// --- KHR_materials_sheen -----------------------------------------------------------------------

struct SheenLayer {
    vec3 colour;
    float roughness; // at least SHEEN_MIN_ROUGHNESS
    float alpha;
    float scaleV; // 1 - max(colour) x E(n.v): what the base keeps of the light toward the eye
};

const float kSheenAlbedo[SHEEN_ALBEDO_SIZE * SHEEN_ALBEDO_SIZE] = float[](SHEEN_ALBEDO_TABLE);

// The sheen lobe's directional albedo E(cos, roughness) (white colour), bilinear in the table.
float sheenAlbedo(float cosine, float roughness) {
    const float last = float(SHEEN_ALBEDO_SIZE - 1);
    vec2 p = clamp(vec2(cosine, roughness), 0.0, 1.0) * last;
    ivec2 i = min(ivec2(p), ivec2(SHEEN_ALBEDO_SIZE - 2));
    vec2 f = p - vec2(i);
    int row = i.y * SHEEN_ALBEDO_SIZE + i.x;
    float lower = mix(kSheenAlbedo[row], kSheenAlbedo[row + 1], f.x);
    float upper =
        mix(kSheenAlbedo[row + SHEEN_ALBEDO_SIZE], kSheenAlbedo[row + SHEEN_ALBEDO_SIZE + 1], f.x);
    return mix(lower, upper, f.y);
}

SheenLayer sheenLayer(float nDotV) {
    SheenLayer s;
    s.colour = uSheenColour * sampleSlot(FORWARD_SLOT_SHEEN_COLOUR, vec4(1.0)).rgb;
    s.roughness = max(uSheenRoughness * sampleSlot(FORWARD_SLOT_SHEEN_ROUGHNESS, vec4(1.0)).a,
                      SHEEN_MIN_ROUGHNESS);
    s.alpha = s.roughness * s.roughness;
    s.scaleV = 1.0 - max3(s.colour) * sheenAlbedo(nDotV, s.roughness);
    return s;
}

// Estevez and Kulla's "Charlie" distribution (Production Friendly Microfacet Sheen BRDF, 2017).
float charlieDistribution(float nDotH, float alpha) {
    float inverse = 1.0 / alpha;
    float sin2 = max(1.0 - nDotH * nDotH, 0.0);
    return (2.0 + inverse) * pow(sin2, 0.5 * inverse) / (2.0 * PI);
}

// Neubelt and Pettineo's visibility (The Order: 1886, SIGGRAPH 2013).
float neubeltVisibility(float nDotL, float nDotV) {
    return 1.0 / (4.0 * (nDotL + nDotV - nDotL * nDotV));
}

// What the base keeps under the sheen for one light: KHR_materials_sheen's
// min(1 - max(colour) E(n.v), 1 - max(colour) E(n.l)).
float sheenScaling(SheenLayer s, float nDotL) {
    return min(s.scaleV, 1.0 - max3(s.colour) * sheenAlbedo(nDotL, s.roughness));
}

// The sheen's reflection of one light of unit radiance, without the cosine.
vec3 sheenDirect(SheenLayer s, float nDotL, float nDotV, float nDotH) {
    return s.colour * charlieDistribution(nDotH, s.alpha) * neubeltVisibility(nDotL, nDotV);
}

// The environment seen through the sheen: the light along the reflection at sheen roughness,
// times the lobe's albedo toward the eye (its split-sum weight: F0 plays no part in sheen).
vec3 sheenEnvironment(SheenLayer s, vec3 n, vec3 v, float nDotV) {
    return s.colour * sheenAlbedo(nDotV, s.roughness) * environmentSpecular(reflect(-v, n),
                                                                             s.roughness);
}
