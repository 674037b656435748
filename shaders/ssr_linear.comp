#version 450 core
// Screen-space reflections, the seed's RLR march: from each reflective pixel, step along the
// reflected view ray in fixed view-space steps, project each step to the screen and compare
// with the depth buffer; the first step behind the surface (within a thickness) is the hit and
// its colour is the reflection. Fades at the screen border and for rays that turn back toward
// the camera, where the screen holds no answer. Weighted by Schlick Fresnel and roughness, and
// added to the lit colour.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D uColour;
layout(binding = 1) uniform sampler2D uDepth; // window depth in [0, 1]
layout(binding = 2) uniform sampler2D uNormalRoughness;
layout(binding = 0, rgba16f) uniform writeonly image2D oColour;

uniform mat4 uProj;
uniform mat4 uInvProj;
uniform int uMaxSteps;
uniform float uStepSize;
uniform float uThickness;
uniform float uMaxDistance;
uniform float uEdgeFade;
uniform float uFacingFade;
uniform float uIntensity;
uniform float uRoughnessCutoff;

vec3 viewPosition(vec2 uv, float depth) {
    vec4 ndc = vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    vec4 v = uInvProj * ndc;
    return v.xyz / v.w;
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(oColour);
    if (any(greaterThanEqual(p, size))) {
        return;
    }
    vec4 base = texelFetch(uColour, p, 0);
    vec4 nr = texelFetch(uNormalRoughness, p, 0);
    float depth = texelFetch(uDepth, p, 0).r;
    float roughness = nr.w;
    if (roughness >= uRoughnessCutoff || depth >= 1.0) {
        imageStore(oColour, p, base);
        return;
    }
    vec2 uv = (vec2(p) + 0.5) / vec2(size);
    vec3 origin = viewPosition(uv, depth);
    vec3 v = normalize(origin);
    vec3 n = normalize(nr.xyz);
    vec3 r = reflect(v, n);
    // View space looks down -Z: r.z > 0 heads back toward the camera.
    float facing = 1.0 - smoothstep(0.0, max(uFacingFade, 1e-4), r.z);
    if (facing <= 0.0) {
        imageStore(oColour, p, base);
        return;
    }
    vec3 hitColour = vec3(0.0);
    float hitWeight = 0.0;
    float step = max(uStepSize, 1e-3);
    int steps = min(uMaxSteps, int(uMaxDistance / step) + 1);
    for (int i = 1; i <= steps; ++i) {
        vec3 q = origin + r * (step * float(i));
        if (q.z >= -1e-4) {
            break; // crossed the eye plane: no longer on screen
        }
        vec4 clip = uProj * vec4(q, 1.0);
        vec2 quv = clip.xy / clip.w * 0.5 + 0.5;
        if (any(lessThan(quv, vec2(0.0))) || any(greaterThan(quv, vec2(1.0)))) {
            break;
        }
        ivec2 qp = clamp(ivec2(quv * vec2(size)), ivec2(0), size - 1);
        float sceneDepth = texelFetch(uDepth, qp, 0).r;
        if (sceneDepth >= 1.0) {
            continue; // sky: nothing to hit here
        }
        float sceneZ = viewPosition(quv, sceneDepth).z;
        float behind = sceneZ - q.z; // > 0: the ray is behind the visible surface
        if (behind > 0.0 && behind < uThickness) {
            vec2 edge = min(quv, 1.0 - quv);
            float fade = uEdgeFade > 0.0 ? clamp(min(edge.x, edge.y) / uEdgeFade, 0.0, 1.0) : 1.0;
            hitColour = texelFetch(uColour, qp, 0).rgb;
            hitWeight = fade;
            break;
        }
    }
    float cosTheta = clamp(dot(-v, n), 0.0, 1.0);
    float fresnel = 0.04 + 0.96 * pow(1.0 - cosTheta, 5.0);
    float gloss = 1.0 - roughness / max(uRoughnessCutoff, 1e-4);
    float w = clamp(hitWeight * facing * fresnel * gloss * uIntensity, 0.0, 1.0);
    vec3 outColour = base.rgb + hitColour * w;
    if (any(isnan(outColour)) || any(isinf(outColour))) {
        outColour = base.rgb;
    }
    imageStore(oColour, p, vec4(outColour, base.a));
}
