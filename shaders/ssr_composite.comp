#version 450 core
// Adds the reflected environment to reflective pixels: the traced reflection where the ray hit
// (blended by its confidence), where it missed the same prefiltered environment at the pixel's
// roughness that the forward pass adds without SSR (environment.glsl), or for
// the planar method the mirrored render on pixels of the mirror plane. Weighted by the
// environment-specular weight the forward pass wrote (Fresnel with its F0 colour, roughness,
// occlusion); or shows
// a debug view.
#include "ssr_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = SSR_COMPOSITE_COLOUR) uniform sampler2D uColour;
layout(binding = SSR_COMPOSITE_REFLECTION) uniform sampler2D uReflection;    // rgb colour, a confidence
layout(binding = SSR_COMPOSITE_NORMAL_ROUGHNESS) uniform sampler2D uNormalRoughness; // oct normal, roughness, weight's max
layout(binding = SSR_COMPOSITE_SPECULAR_CHROMA) uniform sampler2D uSpecularChroma; // weight / its max
layout(binding = SSR_COMPOSITE_DEPTH) uniform sampler2D uDepth;
layout(binding = SSR_COMPOSITE_PLANAR) uniform sampler2D uPlanar;        // planar: mirrored scene colour
layout(binding = SSR_COMPOSITE_STEPS) uniform sampler2D uSteps;        // debug: steps / maxSteps
layout(binding = SSR_COMPOSITE_OUT_COLOUR, rgba16f) uniform writeonly image2D oColour;

uniform float uIntensity;
uniform float uRoughnessCutoff;
uniform int uView;       // SSR_VIEW_*
uniform bool uUsePlanar; // reflections from uPlanar on pixels of the mirror plane
uniform bool uHavePlanar;
uniform mat4 uInvProj;
uniform bool uOrthographic; // view rays are parallel (-Z in view space), not from the origin
uniform mat4 uInvView;
uniform float uPlaneHeight;

#include "environment.glsl"

vec3 octDecode(vec2 e) {
    vec3 v = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (v.z < 0.0) {
        v.xy = (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
    }
    return normalize(v);
}

vec3 heat(float t) {
    t = clamp(t, 0.0, 1.0);
    return clamp(vec3(1.5 - abs(4.0 * t - 3.0), 1.5 - abs(4.0 * t - 2.0), 1.5 - abs(4.0 * t - 1.0)),
                 0.0, 1.0);
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(oColour);
    if (any(greaterThanEqual(p, size))) {
        return;
    }
    vec2 uv = (vec2(p) + 0.5) / vec2(size);
    vec4 base = texelFetch(uColour, p, 0);
    vec4 nr = texelFetch(uNormalRoughness, p, 0);
    float depth = texelFetch(uDepth, p, 0).r;
    bool reflective = nr.z < uRoughnessCutoff && depth < 1.0;

    vec4 viewPos = uInvProj * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    viewPos /= viewPos.w;
    vec3 v = uOrthographic ? vec3(0.0, 0.0, -1.0) : normalize(viewPos.xyz);
    vec3 n = octDecode(nr.xy);
    vec3 rWorld = normalize(mat3(uInvView) * reflect(v, n));
    // The roughness the forward pass wrote for a reflective pixel (2 for the others: no weight).
    vec3 environment = environmentSpecular(rWorld, clamp(nr.z, 0.0, 1.0));
    // The colour of the weight (forward.frag): a gold mirror tints what it reflects, traced or
    // not, exactly as the forward pass tints the environment when SSR is off.
    vec3 weight = reflective ? nr.w * texelFetch(uSpecularChroma, p, 0).rgb : vec3(0.0);

    // Pixels on the mirror plane: where the planar reference is exact.
    float worldY = (uInvView * viewPos).y;
    bool onPlane = reflective && abs(worldY - uPlaneHeight) < 0.02;

    vec4 traced = textureLod(uReflection, uv, 0.0);
    float confidence = clamp(traced.a * uIntensity, 0.0, 1.0);
    vec3 reflection = mix(environment, traced.rgb, confidence);
    if (uUsePlanar) {
        reflection = onPlane ? texelFetch(uPlanar, p, 0).rgb : environment;
        confidence = onPlane ? 1.0 : 0.0;
    }
    vec3 composite = base.rgb + reflection * weight;

    vec3 outColour = composite;
    if (uView == SSR_VIEW_REFLECTION) {
        outColour = reflective ? reflection : vec3(0.0);
    } else if (uView == SSR_VIEW_CONFIDENCE) {
        outColour = reflective ? mix(vec3(0.6, 0.05, 0.05), vec3(0.05, 0.7, 0.1), confidence)
                               : base.rgb * 0.15;
    } else if (uView == SSR_VIEW_STEPS) {
        outColour = reflective ? heat(texelFetch(uSteps, p, 0).r) : base.rgb * 0.15;
    } else if (uView == SSR_VIEW_DIFFERENCE) {
        vec3 reference = base.rgb + (uHavePlanar && onPlane ? texelFetch(uPlanar, p, 0).rgb
                                                            : environment) * weight;
        // Scaled up 4x so small errors show; only where the reference is exact.
        outColour = onPlane ? abs(composite - reference) * 4.0 : base.rgb * 0.15;
    }
    if (any(isnan(outColour)) || any(isinf(outColour))) {
        outColour = base.rgb;
    }
    imageStore(oColour, p, vec4(outColour, base.a));
}
