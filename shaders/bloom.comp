#version 450 core
// bloom: the glow round bright lights, as in Jimenez, "Next Generation Post Processing in Call
// of Duty: Advanced Warfare" (SIGGRAPH 2014). A chain of half-resolution levels: level 0 is the
// HDR colour's light above a soft-knee threshold, 13-tap downsampled; each level above is the
// 13-tap downsample of the one below; then from the top down each level adds the 3x3 tent
// upsample of the one above. The composite adds intensity * level 0 / levels to the colour:
// every filter here keeps the image's mean, so the glow's energy is the thresholded light's
// times the intensity.
//
// The taps are bilinear fetches through the pass's own sampler (linear, clamped to the edge), so
// 13 fetches cover the 36 texels of a downsample. The threshold applies to each tap: a few bright
// texels averaged with dark ones glow a little less than alone (max(x - t, 0) is convex), never
// more, so the glow stays within the light above the threshold.
#include "screen_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = BLOOM_IN_SOURCE) uniform sampler2D uSource; // HDR colour, or the chain
layout(binding = BLOOM_IN_HDR) uniform sampler2D uHdr;       // composite: the HDR colour
layout(binding = BLOOM_OUT, rgba16f) uniform image2D uOut;   // the level, or the result
uniform int uStage;
uniform int uSourceLevel;  // the chain level read (down, up, composite)
uniform float uThreshold;  // prefilter
uniform float uKnee;       // prefilter: knee width, times the threshold
uniform float uIntensity;  // composite: already divided by the level count

// The light above the threshold, with a quadratic knee below it (zero under threshold - knee).
vec3 prefilter(vec3 c) {
    if (any(isnan(c)) || any(isinf(c))) {
        return vec3(0.0); // one broken pixel must not spread over the frame
    }
    c = max(c, vec3(0.0));
    float brightness = max(c.r, max(c.g, c.b));
    float knee = uThreshold * uKnee;
    float soft = clamp(brightness - uThreshold + knee, 0.0, 2.0 * knee);
    soft = soft * soft / (4.0 * knee + 1e-5);
    float contribution = max(soft, brightness - uThreshold) / max(brightness, 1e-5);
    return c * contribution;
}

// The source level at `pos`, in its texel units (texel i spans [i, i + 1]), bilinear.
vec3 bilinear(vec2 pos, ivec2 size) {
    vec3 c = textureLod(uSource, pos / vec2(size), float(uSourceLevel)).rgb;
    return uStage == BLOOM_STAGE_PREFILTER ? prefilter(c) : c;
}

// Jimenez's 13 taps round `c` (source texel units): four 2x2 boxes at the corners and one in
// the middle, weighted 0.125 each and 0.5, which keeps the mean.
vec3 down13(vec2 c, ivec2 size) {
    vec3 a = bilinear(c + vec2(-2, -2), size), b = bilinear(c + vec2(0, -2), size);
    vec3 cc = bilinear(c + vec2(2, -2), size);
    vec3 d = bilinear(c + vec2(-1, -1), size), e = bilinear(c + vec2(1, -1), size);
    vec3 f = bilinear(c + vec2(-2, 0), size), g = bilinear(c, size);
    vec3 h = bilinear(c + vec2(2, 0), size);
    vec3 i = bilinear(c + vec2(-1, 1), size), j = bilinear(c + vec2(1, 1), size);
    vec3 k = bilinear(c + vec2(-2, 2), size), l = bilinear(c + vec2(0, 2), size);
    vec3 m = bilinear(c + vec2(2, 2), size);
    return (d + e + i + j) * 0.125 + (a + cc + k + m) * 0.03125 + (b + f + h + l) * 0.0625 +
           g * 0.125;
}

// The 3x3 tent (1 2 1 / 2 4 2 / 1 2 1, over 16) round `c`, one source texel apart.
vec3 tent(vec2 c, ivec2 size) {
    vec3 sum = bilinear(c, size) * 4.0;
    sum += (bilinear(c + vec2(-1, 0), size) + bilinear(c + vec2(1, 0), size) +
            bilinear(c + vec2(0, -1), size) + bilinear(c + vec2(0, 1), size)) *
           2.0;
    sum += bilinear(c + vec2(-1, -1), size) + bilinear(c + vec2(1, -1), size) +
           bilinear(c + vec2(-1, 1), size) + bilinear(c + vec2(1, 1), size);
    return sum / 16.0;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 outSize = imageSize(uOut);
    if (any(greaterThanEqual(p, outSize))) {
        return;
    }
    ivec2 size = textureSize(uSource, uSourceLevel);
    // Where this texel's centre falls in the source level's texel units.
    vec2 c = (vec2(p) + 0.5) * vec2(size) / vec2(outSize);
    vec3 result;
    if (uStage == BLOOM_STAGE_PREFILTER || uStage == BLOOM_STAGE_DOWN) {
        result = down13(c, size);
    } else if (uStage == BLOOM_STAGE_UP) {
        result = imageLoad(uOut, p).rgb + tent(c, size);
    } else {
        vec4 hdr = texelFetch(uHdr, p, 0);
        result = hdr.rgb + bilinear(c, size) * uIntensity;
        imageStore(uOut, p, vec4(result, hdr.a));
        return;
    }
    imageStore(uOut, p, vec4(result, 1.0));
}
