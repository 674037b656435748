// The texture, image and storage-buffer units of the screen-space passes other than SSR
// (ssr_interface.h), as their C++ (render/passes/) binds them and their GLSL declares them.
// Only #define lines and comments, so it is valid C, C++ and GLSL alike.
#ifndef CLIPHUD_SCREEN_INTERFACE_H
#define CLIPHUD_SCREEN_INTERFACE_H

// msaa-resolve (msaa_resolve.comp): multisampled inputs and their single-sample outputs.
#define MSAA_IN_COLOUR 0
#define MSAA_IN_DEPTH 1
#define MSAA_IN_NORMAL 2 // WITH_NORMALS only
#define MSAA_IN_CHROMA 3 // WITH_NORMALS only: the specular weight's chroma
#define MSAA_IN_UNITS 4
#define MSAA_OUT_COLOUR 0
#define MSAA_OUT_DEPTH 1
#define MSAA_OUT_NORMAL 2
#define MSAA_OUT_CHROMA 3

// tonemap (tonemap.comp).
#define TONEMAP_IN_HDR 0
#define TONEMAP_OUT_DISPLAY 0

// ssr-history's depth copy (copy_depth.comp).
#define COPY_DEPTH_IN 0
#define COPY_DEPTH_OUT 0

// hiz-build (hiz_build.comp): the depth texture, and image unit k for level k of the pyramid
// (unit 0 its copy); one dispatch builds every level, so the pyramid has at most
// 1 + HIZ_GROUP_LEVELS + HIZ_TAIL_LEVELS levels: 8, the image units NVIDIA's GL gives a compute
// shader.
#define HIZ_IN_SOURCE 0
#define HIZ_OUT_COPY 0
#define HIZ_GROUP_LEVELS 5 // levels each work group builds from its own rectangle
#define HIZ_TAIL_LEVELS 2  // levels the last group to finish builds above them
#define HIZ_COUNTER 0      // SSBO: work groups done, for finding the last

// overlay-occlusion (marker_occlusion.comp): the depth texture and two storage buffers.
#define OCCLUSION_IN_DEPTH 0
#define OCCLUSION_PROBES 0
#define OCCLUSION_RESULTS 1

// transmission-copy (transmission_copy.comp): the colour or the level below, the level written.
#define TRANSMISSION_COPY_IN 0
#define TRANSMISSION_COPY_OUT 0

// bloom (bloom.comp): the image a stage reads (the HDR colour, or the chain), the HDR colour
// again for the composite, and the level or image it writes.
#define BLOOM_IN_SOURCE 0
#define BLOOM_IN_HDR 1
#define BLOOM_IN_UNITS 2
#define BLOOM_OUT 0
#define BLOOM_STAGE_PREFILTER 0 // HDR colour -> chain level 0: soft-knee threshold, 13-tap down
#define BLOOM_STAGE_DOWN 1      // level k - 1 -> level k: 13-tap down
#define BLOOM_STAGE_UP 2        // level k += 3x3 tent of level k + 1
#define BLOOM_STAGE_COMPOSITE 3 // HDR colour + intensity * level 0 / levels

#endif
