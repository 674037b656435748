#version 450 core
// Adds the reflected environment to reflective pixels (ssr_composite.glsl): the traced
// reflection, or for the planar method the mirrored render on pixels of the mirror plane; or
// shows a debug view. The default, half-resolution SSR composites in ssr-resolve instead.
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

uniform float uRoughnessCutoff;
uniform int uView;       // SSR_VIEW_*
uniform bool uUsePlanar; // reflections from uPlanar on pixels of the mirror plane
uniform bool uHavePlanar;
uniform mat4 uInvProj;
uniform bool uOrthographic; // view rays are parallel (-Z in view space), not from the origin

#include "ssr_composite.glsl"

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
    Composited c =
        compositePixel(uv, base.rgb, texelFetch(uNormalRoughness, p, 0), texelFetch(uDepth, p, 0).r,
                       texelFetch(uSpecularChroma, p, 0).rgb, textureLod(uReflection, uv, 0.0));
    if (uUsePlanar) {
        c.reflection = c.onPlane ? texelFetch(uPlanar, p, 0).rgb : c.environment;
        c.confidence = c.onPlane ? 1.0 : 0.0;
        c.colour = base.rgb + c.reflection * c.weight;
    }
    bool reflective = c.reflective;
    vec3 composite = c.colour;
    vec3 outColour = composite;
    if (uView == SSR_VIEW_REFLECTION) {
        outColour = reflective ? c.reflection : vec3(0.0);
    } else if (uView == SSR_VIEW_CONFIDENCE) {
        outColour = reflective ? mix(vec3(0.6, 0.05, 0.05), vec3(0.05, 0.7, 0.1), c.confidence)
                               : base.rgb * 0.15;
    } else if (uView == SSR_VIEW_STEPS) {
        outColour = reflective ? heat(texelFetch(uSteps, p, 0).r) : base.rgb * 0.15;
    } else if (uView == SSR_VIEW_DIFFERENCE) {
        vec3 reference = base.rgb + (uHavePlanar && c.onPlane ? texelFetch(uPlanar, p, 0).rgb
                                                              : c.environment) * c.weight;
        // Scaled up 4x so small errors show; only where the reference is exact.
        outColour = c.onPlane ? abs(composite - reference) * 4.0 : base.rgb * 0.15;
    }
    imageStore(oColour, p, vec4(finite(outColour, base.rgb), base.a));
}
