// Shadows of the punctual lights (render/shadows/): lightShadow(record, worldPos, normal) is
// how much of a light reaches the point, 1 lit to 0 in shadow. Record -1: the light casts
// none (and nothing here is read). Directional lights: cascades chosen by view depth, in one
// array texture; spot lights: a tile each of one atlas. PCF over a Poisson disc as wide as
// shadows.filter texels, each tap a hardware comparison (bilinear over 2 x 2 texels); a filter
// of 0 or 1 is that single tap.
#include "forward_interface.h"

struct ShadowRecord {
    mat4 viewProj;
    vec4 rect; // atlas uv offset xy, scale zw
    vec4 info; // x: array layer (-1: atlas), y: cascade count, z: metres per texel (spot: per m)
};

layout(std430, binding = FORWARD_SHADOWS) readonly buffer ShadowRecords {
    vec4 uShadowSplits;  // view depth where cascade i ends
    vec4 uShadowEye;     // xyz, w: filter width in texels
    vec4 uShadowForward; // xyz, w: normal offset in texels
    ShadowRecord uShadowRecords[];
};

layout(binding = FORWARD_UNIT_SHADOW_CASCADES) uniform sampler2DArrayShadow uShadowCascades;
layout(binding = FORWARD_UNIT_SHADOW_ATLAS) uniform sampler2DShadow uShadowAtlas;

const vec2 kShadowDisc[16] = vec2[](
    vec2(-0.9465, -0.1484), vec2(-0.7431, 0.5353), vec2(-0.5863, -0.5879), vec2(-0.3935, 0.1088),
    vec2(-0.2428, 0.8841), vec2(-0.1839, -0.2435), vec2(-0.0628, -0.9395), vec2(0.0506, 0.4212),
    vec2(0.1543, -0.5030), vec2(0.2703, 0.0431), vec2(0.3450, 0.8497), vec2(0.4628, -0.2695),
    vec2(0.5577, 0.4325), vec2(0.6429, -0.7386), vec2(0.8335, 0.1162), vec2(0.9411, -0.3154));

// The fraction of the filter's taps round `uv` that the map sees at or beyond `depth`.
float shadowCascadeTaps(vec2 uv, float layer, float depth) {
    float width = uShadowEye.w;
    if (width <= 1.0) {
        return texture(uShadowCascades, vec4(uv, layer, depth));
    }
    vec2 texel = 1.0 / vec2(textureSize(uShadowCascades, 0).xy);
    float lit = 0.0;
    for (int i = 0; i < 16; ++i) {
        lit += texture(uShadowCascades, vec4(uv + kShadowDisc[i] * (0.5 * width) * texel, layer,
                                             depth));
    }
    return lit / 16.0;
}

// The same in an atlas tile, the taps kept inside it so no neighbour's depth is read.
float shadowAtlasTaps(vec2 uv, vec4 rect, float depth) {
    vec2 texel = 1.0 / vec2(textureSize(uShadowAtlas, 0));
    vec2 lo = rect.xy + 0.5 * texel;
    vec2 hi = rect.xy + rect.zw - 0.5 * texel;
    vec2 at = rect.xy + uv * rect.zw;
    float width = uShadowEye.w;
    if (width <= 1.0) {
        return texture(uShadowAtlas, vec3(clamp(at, lo, hi), depth));
    }
    float lit = 0.0;
    for (int i = 0; i < 16; ++i) {
        vec2 p = clamp(at + kShadowDisc[i] * (0.5 * width) * texel, lo, hi);
        lit += texture(uShadowAtlas, vec3(p, depth));
    }
    return lit / 16.0;
}

float lightShadow(int record, vec3 worldPos, vec3 normal) {
    if (record < 0) {
        return 1.0;
    }
    ShadowRecord r = uShadowRecords[record];
    // The receiver is moved off its surface by the offset times the filter's radius: a wide
    // filter's taps reach further along a sloped receiver, and taps on the light's side of it
    // would otherwise read the surface itself (acne that grows with the filter).
    float normalOffset = uShadowForward.w * max(1.0, 0.5 * uShadowEye.w);
    if (r.info.x < 0.0) {
        // Spot light: a texel grows with the depth from the light (clip w).
        float lightDepth = max((r.viewProj * vec4(worldPos, 1.0)).w, 0.0);
        vec3 p = worldPos + normal * (normalOffset * r.info.z * lightDepth);
        vec4 clip = r.viewProj * vec4(p, 1.0);
        if (clip.w <= 0.0) {
            return 1.0;
        }
        vec3 ndc = clip.xyz / clip.w;
        if (any(greaterThan(abs(ndc), vec3(1.0)))) {
            return 1.0;
        }
        return shadowAtlasTaps(ndc.xy * 0.5 + 0.5, r.rect, ndc.z * 0.5 + 0.5);
    }
    int cascades = int(r.info.y);
    float depth = dot(worldPos - uShadowEye.xyz, uShadowForward.xyz);
    int c = 0;
    while (c < cascades && depth > uShadowSplits[c]) {
        ++c;
    }
    if (c >= cascades) {
        return 1.0; // beyond shadows.distance
    }
    ShadowRecord cascade = uShadowRecords[record + c];
    vec3 p = worldPos + normal * (normalOffset * cascade.info.z);
    vec3 ndc = (cascade.viewProj * vec4(p, 1.0)).xyz;
    float lit = shadowCascadeTaps(ndc.xy * 0.5 + 0.5, cascade.info.x, ndc.z * 0.5 + 0.5);
    // The last tenth of the shadow distance fades to lit, so the shadows' end is no line.
    float end = uShadowSplits[cascades - 1];
    return mix(lit, 1.0, smoothstep(0.9 * end, end, depth));
}
