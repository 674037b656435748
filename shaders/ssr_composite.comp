#version 450 core
// Adds reflections to the lit colour on reflective pixels, weighted by Schlick Fresnel, by
// gloss (1 - roughness / cut-off) and by the trace's confidence; or shows a debug view.
// Reflections come from the screen-space trace (possibly at half resolution: sampled
// bilinearly) or, for the planar method, from the mirrored render of the scene.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D uColour;
layout(binding = 1) uniform sampler2D uReflection;      // rgb colour, a confidence
layout(binding = 2) uniform sampler2D uNormalRoughness;
layout(binding = 3) uniform sampler2D uDepth;
layout(binding = 4) uniform sampler2D uPlanar;          // planar: mirrored scene colour
layout(binding = 5) uniform sampler2D uSteps;           // debug: steps / maxSteps
layout(binding = 0, rgba16f) uniform writeonly image2D oColour;

uniform float uIntensity;
uniform float uRoughnessCutoff;
uniform int uView;      // 0 composite, 1 reflection, 2 confidence, 3 steps, 4 difference
uniform bool uUsePlanar; // reflections from uPlanar on pixels of the mirror plane
uniform bool uHavePlanar;
uniform mat4 uInvProj;
uniform mat4 uInvView;
uniform float uPlaneHeight;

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
    bool reflective = nr.w < uRoughnessCutoff && depth < 1.0;

    vec4 viewPos = uInvProj * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    viewPos /= viewPos.w;
    vec3 v = normalize(viewPos.xyz);
    vec3 n = normalize(nr.xyz);
    float cosTheta = clamp(dot(-v, n), 0.0, 1.0);
    float fresnel = 0.04 + 0.96 * pow(1.0 - cosTheta, 5.0);
    float gloss = 1.0 - nr.w / max(uRoughnessCutoff, 1e-4);
    float weight = reflective ? clamp(fresnel * gloss * uIntensity, 0.0, 1.0) : 0.0;

    // Pixels on the mirror plane: where the planar reference is exact.
    float worldY = (uInvView * viewPos).y;
    bool onPlane = reflective && abs(worldY - uPlaneHeight) < 0.02;

    vec4 traced = textureLod(uReflection, uv, 0.0);
    vec4 reflection = traced;
    if (uUsePlanar) {
        reflection = onPlane ? vec4(texelFetch(uPlanar, p, 0).rgb, 1.0) : vec4(0.0);
    }
    vec3 composite = base.rgb + reflection.rgb * reflection.a * weight;

    vec3 outColour = composite;
    if (uView == 1) {
        outColour = reflective ? reflection.rgb * reflection.a : vec3(0.0);
    } else if (uView == 2) {
        outColour = reflective ? mix(vec3(0.6, 0.05, 0.05), vec3(0.05, 0.7, 0.1), reflection.a)
                               : base.rgb * 0.15;
    } else if (uView == 3) {
        outColour = reflective ? heat(texelFetch(uSteps, p, 0).r) : base.rgb * 0.15;
    } else if (uView == 4) {
        vec3 reference = base.rgb;
        if (uHavePlanar && onPlane) {
            reference += texelFetch(uPlanar, p, 0).rgb * weight;
        }
        // Scaled up 4x so small errors show; only where the reference is exact.
        outColour = onPlane ? abs(composite - reference) * 4.0 : base.rgb * 0.15;
    }
    if (any(isnan(outColour)) || any(isinf(outColour))) {
        outColour = base.rgb;
    }
    imageStore(oColour, p, vec4(outColour, base.a));
}
