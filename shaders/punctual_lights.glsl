// The scene's punctual lights (KHR_lights_punctual), packed by render/lighting/light_list.cpp
// into a storage buffer in Scene::lights order. lightIncidence gives what one of them shines on a
// point: the direction toward it and the radiance arriving, after distance, range and cone.
#include "forward_interface.h"

struct PunctualLight {
    vec4 position;  // xyz, w: 0 directional, 1 point, 2 spot, -1 off
    vec4 direction; // xyz direction the light travels, w: range (0: directional)
    vec4 radiance;  // colour * intensity
    vec4 cone;      // spot: scale and offset of the angular attenuation; z: shadow record
};

layout(std430, binding = FORWARD_LIGHTS) readonly buffer PunctualLights {
    PunctualLight uLights[];
};

// False when light `i` sends nothing to `worldPos`; else `l` (unit, toward the light) and the
// radiance arriving along it.
bool lightIncidence(int i, vec3 worldPos, out vec3 l, out vec3 radiance) {
    PunctualLight light = uLights[i];
    int type = int(light.position.w);
    l = vec3(0.0, 1.0, 0.0);
    radiance = vec3(0.0);
    if (type < 0) {
        return false;
    }
    float attenuation = 1.0;
    if (type == 0) {
        l = -light.direction.xyz;
    } else {
        vec3 toLight = light.position.xyz - worldPos;
        float d2 = max(dot(toLight, toLight), 1e-8);
        l = toLight * inversesqrt(d2);
        float range = light.direction.w;
        float r = d2 / (range * range);
        // KHR_lights_punctual's recommended window: zero at the range, smooth before it.
        attenuation = clamp(1.0 - r * r, 0.0, 1.0) / d2;
        if (type == 2) {
            float cd = dot(light.direction.xyz, -l);
            float a = clamp(cd * light.cone.x + light.cone.y, 0.0, 1.0);
            attenuation *= a * a;
        }
    }
    radiance = light.radiance.rgb * attenuation;
    return attenuation > 0.0;
}
