#version 450 core
// The closest-depth pyramid for Hi-Z tracing, every level in one dispatch: each texel holds the
// smallest (closest) window depth of the texels it covers one level down. Odd sizes fold the
// extra row or column into the last texel, so no texel is ever skipped and a cell's minimum is
// never too far.
//
// One work group per texel of level HIZ_GROUP_LEVELS (or of the top level, for small images).
// That texel covers a rectangle of the depth buffer (2^L texels a side, or up to the border for
// the last of a row or column, which the folds widen to at most 2^(L+1) - 1), and so does every
// texel below it: the group loads its rectangle into shared memory once and builds every level
// in between there. The last group to finish (a counter in a storage buffer) then builds the
// levels above from the group levels' top, which every group has written by then. One dispatch
// instead of one per level or per five: on the GPU each dispatch and the barrier after it cost
// more than the arithmetic of the small levels.
#include "screen_interface.h"
layout(local_size_x = 16, local_size_y = 16) in;

const int kMaxLevels = HIZ_GROUP_LEVELS;
const int kMaxSpan = (2 << kMaxLevels) - 1; // depth texels a side of the widest rectangle

layout(binding = HIZ_IN_SOURCE) uniform sampler2D uDepth;
layout(binding = HIZ_OUT_COPY, r32f) uniform writeonly image2D oCopy; // level 0
layout(binding = 1, r32f) uniform writeonly image2D oLevel1;
layout(binding = 2, r32f) uniform writeonly image2D oLevel2;
layout(binding = 3, r32f) uniform writeonly image2D oLevel3;
layout(binding = 4, r32f) uniform writeonly image2D oLevel4;
// Read back by the last group: coherent, so it sees what the other groups wrote.
layout(binding = 5, r32f) coherent uniform image2D oLevel5;
layout(binding = 6, r32f) coherent uniform image2D oLevel6;
layout(binding = 7, r32f) coherent uniform image2D oLevel7;
layout(std430, binding = HIZ_COUNTER) coherent buffer GroupsDone {
    uint groupsDone; // zero between dispatches: the last group puts it back
};
uniform ivec2 uSize; // the depth buffer's (not textureSize: see the llvmpipe note in ssr_trace)
uniform int uLevels; // levels the groups build above level 0, 0..HIZ_GROUP_LEVELS
uniform int uTail;   // levels the last group builds above those, 0..HIZ_TAIL_LEVELS

shared float sEven[kMaxSpan * kMaxSpan];            // the depth, then levels 2, 4
shared float sOdd[(kMaxSpan / 2) * (kMaxSpan / 2)]; // levels 1, 3, 5
shared bool sLast;

// Size of level k, by the mip rule.
ivec2 levelSize(int k) {
    ivec2 s = uSize;
    for (int i = 0; i < k; ++i) {
        s = max(s / 2, ivec2(1));
    }
    return s;
}

void store(int k, ivec2 p, float v) {
    switch (k) {
    case 1: imageStore(oLevel1, p, vec4(v)); break;
    case 2: imageStore(oLevel2, p, vec4(v)); break;
    case 3: imageStore(oLevel3, p, vec4(v)); break;
    case 4: imageStore(oLevel4, p, vec4(v)); break;
    case 5: imageStore(oLevel5, p, vec4(v)); break;
    case 6: imageStore(oLevel6, p, vec4(v)); break;
    default: imageStore(oLevel7, p, vec4(v)); break;
    }
}

// A texel of level 5 or 6, for the levels above them (the tail).
float loadLevel(int k, ivec2 p) {
    return k == 5 ? imageLoad(oLevel5, p).r : imageLoad(oLevel6, p).r;
}

float readLevel(int k, int index) { return (k & 1) == 0 ? sEven[index] : sOdd[index]; }

void writeLevel(int k, int index, float v) {
    if ((k & 1) == 0) {
        sEven[index] = v;
    } else {
        sOdd[index] = v;
    }
}

// The texels of level k - 1 that texel p of level k covers: 2 a side, 3 on an axis where the
// level below is odd and p is its last.
ivec2 footprint(ivec2 p, ivec2 below, ivec2 size) {
    ivec2 extent = ivec2(2);
    for (int axis = 0; axis < 2; ++axis) {
        if ((below[axis] & 1) == 1 && p[axis] == size[axis] - 1) {
            extent[axis] = 3;
        }
    }
    return extent;
}

void main() {
    const ivec2 group = ivec2(gl_WorkGroupID.xy);
    const ivec2 topSize = levelSize(uLevels);

    // This group's rectangle at each level k: its first texel and how many a side.
    ivec2 first[kMaxLevels + 1];
    ivec2 count[kMaxLevels + 1];
    for (int k = 0; k <= uLevels; ++k) {
        int shift = uLevels - k;
        ivec2 start = group << shift;
        ivec2 end = mix((group + 1) << shift, levelSize(k), equal(group, topSize - 1));
        first[k] = start;
        count[k] = max(end - start, ivec2(0));
    }

    // Threads stride over each rectangle in 2D: no integer division per texel.
    const ivec2 lane = ivec2(gl_LocalInvocationID.xy);
    const ivec2 lanes = ivec2(gl_WorkGroupSize.xy);
    for (int y = lane.y; y < count[0].y; y += lanes.y) {
        for (int x = lane.x; x < count[0].x; x += lanes.x) {
            ivec2 p = first[0] + ivec2(x, y);
            float d = texelFetch(uDepth, p, 0).r;
            sEven[y * count[0].x + x] = d;
            imageStore(oCopy, p, vec4(d));
        }
    }
    barrier();

    for (int k = 1; k <= uLevels; ++k) {
        ivec2 below = levelSize(k - 1);
        ivec2 size = levelSize(k);
        for (int y = lane.y; y < count[k].y; y += lanes.y) {
            for (int x = lane.x; x < count[k].x; x += lanes.x) {
                ivec2 p = first[k] + ivec2(x, y);
                ivec2 base = p * 2;
                ivec2 extent = footprint(p, below, size);
                float m = 1.0;
                for (int j = 0; j < extent.y; ++j) {
                    for (int i = 0; i < extent.x; ++i) {
                        ivec2 q = min(base + ivec2(i, j), below - 1) - first[k - 1];
                        m = min(m, readLevel(k - 1, q.y * count[k - 1].x + q.x));
                    }
                }
                writeLevel(k, y * count[k].x + x, m);
                store(k, p, m);
            }
        }
        barrier();
    }
    if (uTail == 0) {
        return;
    }

    // Publish this group's top texel, then count the group as done; the last one goes on.
    memoryBarrierImage();
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
        const uint groups = gl_NumWorkGroups.x * gl_NumWorkGroups.y;
        sLast = atomicAdd(groupsDone, 1u) == groups - 1u;
        if (sLast) {
            groupsDone = 0u;
        }
    }
    barrier();
    if (!sLast) {
        return;
    }
    const int thread = int(gl_LocalInvocationIndex);
    const int threads = lanes.x * lanes.y;
    for (int k = uLevels + 1; k <= uLevels + uTail; ++k) {
        ivec2 below = levelSize(k - 1);
        ivec2 size = levelSize(k);
        for (int index = thread; index < size.x * size.y; index += threads) {
            ivec2 p = ivec2(index % size.x, index / size.x);
            ivec2 base = p * 2;
            ivec2 extent = footprint(p, below, size);
            float m = 1.0;
            for (int j = 0; j < extent.y; ++j) {
                for (int i = 0; i < extent.x; ++i) {
                    m = min(m, loadLevel(k - 1, min(base + ivec2(i, j), below - 1)));
                }
            }
            store(k, p, m);
        }
        memoryBarrierImage();
        barrier();
    }
}
