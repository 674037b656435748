#version 450 core
// Deferred shading's lights: the punctual lights (clustered or all, shadows included) on each
// pixel the forward pass left them to (forward.frag's deferDirect: the base lobes alone, opaque),
// added to its colour, which already holds emission and the environment. The same BRDF, light
// loop and shadow lookups as the forward pass, from the surface data it wrote: the position
// from the view depth, the shading normal from normal+roughness, the base colour, metallic,
// roughness, dielectric F0 and geometric normal (the shadow lookup's offset) from the surface
// targets. One invocation per pixel: on GPUs that run fragment shaders on a small part of the
// chip, the light loop runs on all of it.
#include "forward_interface.h"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = DEFERRED_IN_DEPTH) uniform sampler2D uViewDepth;
layout(binding = DEFERRED_IN_NORMAL) uniform sampler2D uNormalRoughness;
layout(binding = DEFERRED_IN_BASE) uniform sampler2D uSurfaceBase;
layout(binding = DEFERRED_IN_SHAPE) uniform sampler2D uSurfaceShape;
layout(binding = DEFERRED_OUT_COLOUR, rgba16f) uniform image2D ioColour;

uniform int uLightCount; // lights in the punctual_lights.glsl buffer
uniform vec3 uEye;
uniform bool uOrthographic;
uniform vec3 uTowardEye;
uniform mat4 uInvView;
uniform mat4 uInvProj;

#include "brdf.glsl"
#include "punctual_lights.glsl"
#include "shadows.glsl"
#include "light_clusters.glsl"
#include "oct_normal.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(ioColour);
    if (any(greaterThanEqual(p, size))) {
        return;
    }
    vec4 shape = texelFetch(uSurfaceShape, p, 0);
    float roughness = shape.z;
    if (roughness <= 0.0) {
        return; // sky, or shaded forward
    }
    // The pixel's view ray through two points (perspective or orthographic), and the point on
    // it at the stored view depth.
    vec2 ndc = (vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec4 a = uInvProj * vec4(ndc, -1.0, 1.0);
    vec4 b = uInvProj * vec4(ndc, 0.0, 1.0);
    vec3 near = a.xyz / a.w;
    vec3 far = b.xyz / b.w;
    float viewDepth = texelFetch(uViewDepth, p, 0).r;
    vec3 viewPos = mix(near, far, (-viewDepth - near.z) / (far.z - near.z));
    vec3 worldPos = (uInvView * vec4(viewPos, 1.0)).xyz;
    mat3 toWorld = mat3(uInvView);
    vec3 n = normalize(toWorld * octDecode(texelFetch(uNormalRoughness, p, 0).xy));
    vec3 geometric = normalize(toWorld * octDecode(shape.xy));
    vec4 base = texelFetch(uSurfaceBase, p, 0);
    float metallic = base.a;
    vec3 v = uOrthographic ? uTowardEye : normalize(uEye - worldPos);
    float nDotV = max(dot(n, v), 1e-4);
    float alpha = roughness * roughness;
    vec3 f0 = mix(vec3(shape.w), base.rgb, metallic);
    vec3 f90 = vec3(1.0);
    vec3 diffuseColour = (1.0 - metallic) * base.rgb;

    vec3 direct = vec3(0.0);
    LightLoop lights = lightLoop(vec2(p) + 0.5, viewDepth);
    for (int k = 0; k < lights.count; ++k) {
        int i = lightLoopIndex(lights, k);
        vec3 l;
        vec3 radiance;
        if (!lightIncidence(i, worldPos, l, radiance)) {
            continue;
        }
        radiance *= lightShadow(int(uLights[i].cone.z), worldPos, geometric);
        float nDotL = max(dot(n, l), 0.0);
        if (nDotL <= 0.0) {
            continue;
        }
        float nDotH;
        direct += baseLobes(n, v, l, nDotV, nDotL, alpha, f0, f90, diffuseColour, nDotH) *
                  radiance * nDotL;
    }
    vec4 colour = imageLoad(ioColour, p);
    imageStore(ioColour, p, vec4(colour.rgb + direct, colour.a));
}
