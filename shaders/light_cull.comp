#version 450 core
// Clustered light culling (the light-cull pass; render/lighting/light_clusters.cpp is its CPU
// reference): one invocation per cluster of the view. The CPU has listed the point and spot
// lights whose range meets the view frustum (lightsInView) in the index list, after the
// directional ones. Each work group reads them LIGHT_CLUSTER_GROUP at a time into shared
// memory, in view space, and every cluster tests each one's range sphere against its box. Two sweeps: the first counts, so a
// cluster can reserve one contiguous run of the index list with a single atomic; the second
// writes the run. A run that does not fit is cut to what is left and the rest counted as
// dropped (the renderer grows the list for the next frame); nothing is written out of bounds.
#include "light_cluster_interface.h"
#include "punctual_lights.glsl"

layout(local_size_x = LIGHT_CLUSTER_GROUP) in;

layout(std430, binding = LIGHT_CLUSTER_GRID) buffer ClusterGrid {
    uvec4 uHeader; // indices used (starts at the directional count), dropped, capacity
    uvec2 uCells[];
};
// Read: the candidates at [uCandidateFirst, + uCandidateCount); written: the runs after them.
layout(std430, binding = LIGHT_CLUSTER_INDICES) buffer ClusterIndices {
    uint uIndices[];
};

uniform int uCandidateFirst;
uniform int uCandidateCount;
uniform mat4 uView;
uniform mat4 uInvProj;
uniform ivec3 uGrid;
uniform vec2 uDepthRange; // view depth of the first slice's front and the last one's back
uniform bool uOrthographic;

shared vec4 sSpheres[LIGHT_CLUSTER_GROUP]; // view-space centre, radius (0: none)
shared uint sLight[LIGHT_CLUSTER_GROUP];   // its index in the light buffer

float sliceDepth(int z) {
    float t = float(z) / float(uGrid.z);
    return uOrthographic ? mix(uDepthRange.x, uDepthRange.y, t)
                         : uDepthRange.x * pow(uDepthRange.y / uDepthRange.x, t);
}

void clusterBox(ivec3 c, out vec3 lo, out vec3 hi) {
    float d0 = sliceDepth(c.z);
    float d1 = sliceDepth(c.z + 1);
    lo = vec3(1e30);
    hi = vec3(-1e30);
    for (int corner = 0; corner < 4; ++corner) {
        vec2 ndc = 2.0 * vec2(c.x + (corner & 1), c.y + (corner >> 1)) / vec2(uGrid.xy) - 1.0;
        vec4 p = uInvProj * vec4(ndc, -1.0, 1.0);
        vec3 v = p.xyz / p.w;
        vec3 q0 = uOrthographic ? vec3(v.xy, -d0) : v * (d0 / max(-v.z, 1e-20));
        vec3 q1 = uOrthographic ? vec3(v.xy, -d1) : v * (d1 / max(-v.z, 1e-20));
        lo = min(lo, min(q0, q1));
        hi = max(hi, max(q0, q1));
    }
    float pad = 1e-4 * max(1.0, d1);
    lo -= pad;
    hi += pad;
}

bool touches(vec4 sphere, vec3 lo, vec3 hi) {
    vec3 d = sphere.xyz - clamp(sphere.xyz, lo, hi);
    return sphere.w > 0.0 && dot(d, d) <= sphere.w * sphere.w;
}

void loadLights(int base) {
    int j = base + int(gl_LocalInvocationID.x);
    vec4 sphere = vec4(0.0);
    uint index = 0u;
    if (j < uCandidateCount) {
        index = uIndices[uCandidateFirst + j];
        PunctualLight light = uLights[index];
        sphere = vec4((uView * vec4(light.position.xyz, 1.0)).xyz, light.direction.w);
    }
    sSpheres[gl_LocalInvocationID.x] = sphere;
    sLight[gl_LocalInvocationID.x] = index;
}

void main() {
    int total = uGrid.x * uGrid.y * uGrid.z;
    int cluster = int(gl_GlobalInvocationID.x);
    bool inGrid = cluster < total;
    ivec3 c = ivec3(cluster % uGrid.x, (cluster / uGrid.x) % uGrid.y, cluster / (uGrid.x * uGrid.y));
    vec3 lo = vec3(0.0);
    vec3 hi = vec3(0.0);
    if (inGrid) {
        clusterBox(c, lo, hi);
    }

    uint count = 0u;
    for (int base = 0; base < uCandidateCount; base += LIGHT_CLUSTER_GROUP) {
        loadLights(base);
        barrier();
        int n = min(LIGHT_CLUSTER_GROUP, uCandidateCount - base);
        for (int j = 0; inGrid && j < n; ++j) {
            count += touches(sSpheres[j], lo, hi) ? 1u : 0u;
        }
        barrier();
    }

    uint offset = 0u;
    uint kept = 0u;
    if (inGrid && count > 0u) {
        offset = atomicAdd(uHeader.x, count);
        uint capacity = uHeader.z;
        kept = offset >= capacity ? 0u : min(count, capacity - offset);
        if (kept < count) {
            atomicAdd(uHeader.y, count - kept);
        }
    }
    // Every invocation of the group takes part in the barriers, whether it writes or not.
    uint written = 0u;
    for (int base = 0; base < uCandidateCount; base += LIGHT_CLUSTER_GROUP) {
        loadLights(base);
        barrier();
        int n = min(LIGHT_CLUSTER_GROUP, uCandidateCount - base);
        for (int j = 0; inGrid && written < kept && j < n; ++j) {
            if (touches(sSpheres[j], lo, hi)) {
                uIndices[offset + written] = sLight[j];
                ++written;
            }
        }
        barrier();
    }
    if (inGrid) {
        uCells[cluster] = uvec2(offset, kept);
    }
}
