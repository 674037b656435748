// Clustered light culling (render/lighting/light_clusters.h, shaders/light_cull.comp,
// shaders/light_clusters.glsl): the storage bindings of its two buffers and the work group
// size of the cull. Bindings 2 and 3 of the forward pass (0: instances, 1: the lights).
// Only #define lines and comments, so it is valid C, C++ and GLSL alike.
#ifndef CLIPHUD_LIGHT_CLUSTER_INTERFACE_H
#define CLIPHUD_LIGHT_CLUSTER_INTERFACE_H

// uint light indices: the directional lights' first (written by the CPU), then every
// cluster's run of point and spot lights (written by the cull).
#define LIGHT_CLUSTER_INDICES 2
// A header (uvec4: indices used, indices dropped for want of room, capacity, unused), then
// one uvec2 (offset into the indices, count) per cluster, x fastest, then y, then depth.
#define LIGHT_CLUSTER_GRID 3
// Clusters per work group of the cull, which is also how many lights it reads at a time.
#define LIGHT_CLUSTER_GROUP 64

#endif
