// One pixel's reflection added to its lit colour: the traced reflection where the ray hit
// (blended by its confidence), where it missed the same prefiltered environment at the pixel's
// roughness that the forward pass adds without SSR (environment.glsl). Weighted by the
// environment-specular weight the forward pass wrote (Fresnel with its F0 colour, roughness,
// occlusion). Shared by ssr_composite.comp and by ssr-resolve when it composites in place
// (ssr_trace.glsl with COMPOSITE), so both give the same colour.
// The includer declares uInvProj, uOrthographic and uRoughnessCutoff (this frame's camera).
#include "environment.glsl"
#include "oct_normal.glsl"

uniform float uIntensity;
uniform mat4 uInvView;
uniform float uPlaneHeight;

struct Composited {
    vec3 colour;      // lit colour + reflection x weight
    vec3 reflection;  // what the pixel reflects
    vec3 environment; // what a miss shows
    vec3 weight;
    float confidence;
    bool reflective;
    bool onPlane; // on the mirror plane, where the planar reference is exact
};

// base: the lit colour; nr: oct normal, roughness (2 where none), the weight's largest
// component; chroma: the weight over that; traced: reflected colour and confidence.
Composited compositePixel(vec2 uv, vec3 base, vec4 nr, float depth, vec3 chroma, vec4 traced) {
    Composited c;
    c.reflective = nr.z < uRoughnessCutoff && depth < 1.0;
    vec4 viewPos = uInvProj * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    viewPos /= viewPos.w;
    vec3 v = uOrthographic ? vec3(0.0, 0.0, -1.0) : normalize(viewPos.xyz);
    vec3 rWorld = normalize(mat3(uInvView) * reflect(v, octDecode(nr.xy)));
    c.environment = environmentSpecular(rWorld, clamp(nr.z, 0.0, 1.0));
    // A gold mirror tints what it reflects, traced or not, exactly as the forward pass tints
    // the environment when SSR is off.
    c.weight = c.reflective ? nr.w * chroma : vec3(0.0);
    c.onPlane = c.reflective && abs((uInvView * viewPos).y - uPlaneHeight) < 0.02;
    c.confidence = clamp(traced.a * uIntensity, 0.0, 1.0);
    c.reflection = mix(c.environment, traced.rgb, c.confidence);
    c.colour = base + c.reflection * c.weight;
    return c;
}

// What is stored: the composite, or the lit colour where it is not a number.
vec3 finite(vec3 colour, vec3 base) {
    return any(isnan(colour)) || any(isinf(colour)) ? base : colour;
}
