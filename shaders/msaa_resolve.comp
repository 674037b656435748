#version 450 core
// MSAA resolve for the screen-space passes. Colour: the samples averaged with 1/(1+luma)
// weights (Karis 2014), so a bright sample does not bleed a halo across an edge after tone
// mapping. Depth: by default the closest sample (render.msaaDepth; an average is a depth where
// no surface is, which is what makes SSR halo along silhouettes). Normal and roughness: from
// the sample the depth came from, so they describe the same surface; so does the specular
// weight's chroma.
#include "screen_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = MSAA_IN_COLOUR) uniform sampler2DMS uColour;
layout(binding = MSAA_IN_DEPTH) uniform sampler2DMS uDepth;
layout(binding = MSAA_IN_NORMAL) uniform sampler2DMS uNormal;
layout(binding = MSAA_IN_CHROMA) uniform sampler2DMS uChroma;
uniform int uSamples;
// 0: the closest sample (what the SSR passes need); 1: sample 0; 2: the average of the samples,
// kept only so the benchmark and the tests can show the halos it makes.
uniform int uDepthMode;

layout(binding = MSAA_OUT_COLOUR, rgba16f) uniform writeonly image2D oColour;
layout(binding = MSAA_OUT_DEPTH, r32f) uniform writeonly image2D oDepth;
#ifdef WITH_NORMALS
layout(binding = MSAA_OUT_NORMAL, rgba16f) uniform writeonly image2D oNormal;
layout(binding = MSAA_OUT_CHROMA, rgb10_a2) uniform writeonly image2D oChroma;
#endif

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(oColour)))) {
        return;
    }
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    float closest = 2.0;
    int closestSample = 0;
    float depthSum = 0.0;
    for (int s = 0; s < uSamples; ++s) {
        vec3 c = texelFetch(uColour, p, s).rgb;
        float w = 1.0 / (1.0 + max(dot(c, vec3(0.2126, 0.7152, 0.0722)), 0.0));
        sum += c * w;
        weights += w;
        float d = texelFetch(uDepth, p, s).r;
        depthSum += d;
        if (d < closest) {
            closest = d;
            closestSample = s;
        }
    }
    imageStore(oColour, p, vec4(sum / max(weights, 1e-8), 1.0));
    float depth = closest;
    int normalSample = closestSample;
    if (uDepthMode == 1) {
        depth = texelFetch(uDepth, p, 0).r;
        normalSample = 0;
    } else if (uDepthMode == 2) {
        depth = depthSum / float(max(uSamples, 1));
        normalSample = 0;
    }
    imageStore(oDepth, p, vec4(depth));
#ifdef WITH_NORMALS
    imageStore(oNormal, p, texelFetch(uNormal, p, normalSample));
    imageStore(oChroma, p, texelFetch(uChroma, p, normalSample));
#endif
}
