#version 450 core
// The background behind the scene, in linear HDR: the environment the scene is lit with
// (environment.glsl's rotation and intensity), sharp. The built-in sky is drawn from its own
// function, with the sun's disc and glow on top (the sun lights the scene as a light, so its
// disc is in the background only); an image from the environment cubemap at mip 0.
in vec2 vNdc;

uniform mat4 uInvViewProj; // inverse of projection * rotation-only view
uniform bool uOrthographic; // parallel rays: the direction from the near to the far plane
uniform int uBackground;    // ENV_BACKGROUND_*
uniform vec3 uSunDirection;
uniform vec3 uSunRadiance;
uniform vec3 uSkyZenith;
uniform vec3 uSkyHorizon;

#include "environment.glsl"
#include "sky_radiance.glsl"
layout(binding = ENV_UNIT_SOURCE) uniform samplerCube uEnvSource;

layout(location = 0) out vec4 oColour;

void main() {
    vec4 far = uInvViewProj * vec4(vNdc, 1.0, 1.0);
    vec3 dir = normalize(far.xyz / far.w);
    if (uOrthographic) {
        dir = normalize(far.xyz - (uInvViewProj * vec4(vNdc, -1.0, 1.0)).xyz);
    }
    vec3 colour;
    if (uBackground == ENV_BACKGROUND_SKY) {
        colour = skyRadiance(dir, uSkyZenith, uSkyHorizon) * uEnvIntensity +
                 skySun(dir, uSunDirection, uSunRadiance);
    } else {
        colour = textureLod(uEnvSource, uEnvRotation * dir, 0.0).rgb * uEnvIntensity;
    }
    oColour = vec4(colour, 1.0);
}
