#version 450 core
// Is scene geometry in front of a HUD marker? One invocation per probe: the marker's pixel (HUD
// coordinates, origin top-left), its window depth and a tolerance in metres (the object's own
// size, so the object's surface does not hide its own centre). Occluded when even the farthest
// depth of the 3x3 pixels around it is nearer than the marker by more than the tolerance, so a
// thin pole crossing the marker does not hide it.
#include "screen_interface.h"
layout(local_size_x = 64) in;

layout(binding = OCCLUSION_IN_DEPTH) uniform sampler2D uDepth; // window depth in r

struct Probe {
    vec2 pixel;
    float depth;
    float tolerance;
};
layout(std430, binding = OCCLUSION_PROBES) readonly buffer Probes { Probe probes[]; };
layout(std430, binding = OCCLUSION_RESULTS) writeonly buffer Results { uint occluded[]; };

uniform int uCount;
uniform mat4 uInvProj;

float viewDistance(float depth) {
    vec4 v = uInvProj * vec4(0.0, 0.0, depth * 2.0 - 1.0, 1.0);
    return -v.z / v.w;
}

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= uCount) {
        return;
    }
    Probe p = probes[i];
    ivec2 size = textureSize(uDepth, 0);
    ivec2 centre = ivec2(floor(p.pixel.x), size.y - 1 - int(floor(p.pixel.y)));
    float farthest = 0.0;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 q = clamp(centre + ivec2(dx, dy), ivec2(0), size - 1);
            farthest = max(farthest, texelFetch(uDepth, q, 0).r);
        }
    }
    bool hidden = farthest < 1.0 && p.depth <= 1.0 &&
                  viewDistance(farthest) < viewDistance(p.depth) - p.tolerance;
    occluded[i] = hidden ? 1u : 0u;
}
