#version 450 core
// env-prefilter, step 1: the environment into a cubemap (mip 0; the caller makes the rest of the
// chain), from the equirectangular image, or with SKY defined from the built-in sky without its
// sun. 2x2 samples per texel, so an image finer than the face is averaged, not point sampled.
#include "environment_interface.h"
#include "ibl_common.glsl"
#include "sky_radiance.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(binding = IBL_IN) uniform sampler2D uEquirect;
layout(binding = IBL_OUT, rgba16f) uniform writeonly imageCube oCube;
uniform int uSize;
uniform vec3 uSkyZenith;
uniform vec3 uSkyHorizon;

vec3 radiance(vec3 d) {
#ifdef SKY
    return skyRadiance(d, uSkyZenith, uSkyHorizon);
#else
    return textureLod(uEquirect, equirectUv(d), 0.0).rgb;
#endif
}

void main() {
    ivec3 texel = ivec3(gl_GlobalInvocationID);
    if (texel.x >= uSize || texel.y >= uSize) {
        return;
    }
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 2; ++j) {
        for (int i = 0; i < 2; ++i) {
            // Texel (x, y) at 2x the resolution: the four quarters of this texel.
            ivec3 fine = ivec3(texel.xy * 2 + ivec2(i, j), texel.z);
            sum += radiance(cubeDirection(fine, uSize * 2));
        }
    }
    // Half floats end at 65504: a sun in the image stays very bright instead of infinite.
    imageStore(oCube, texel, vec4(min(sum * 0.25, vec3(65000.0)), 1.0));
}
