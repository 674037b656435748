#version 450 core
// Up to five levels of the closest-depth pyramid in one dispatch, for Hi-Z tracing: each texel
// holds the smallest (closest) window depth of the texels it covers one level down. Odd sizes
// fold the extra row or column into the last texel, so no texel is ever skipped and a cell's
// minimum is never too far.
//
// One work group per texel of the top level it writes. That texel covers a rectangle of the
// source level (2^L texels a side, or up to the border for the last of a row or column, which
// the folds widen to at most 2^(L+1) - 1), and so does every texel below it: the group loads
// its rectangle into shared memory once and builds every level in between there. One dispatch
// instead of one per level: on the GPU each dispatch and its barrier cost more than the
// arithmetic of the small levels.
#include "screen_interface.h"
layout(local_size_x = 16, local_size_y = 16) in;

const int kMaxLevels = HIZ_LEVELS_PER_DISPATCH;
const int kMaxSpan = (2 << kMaxLevels) - 1; // source texels a side of the widest rectangle

layout(binding = HIZ_IN_SOURCE) uniform sampler2D uSource; // the depth buffer, or the pyramid itself
layout(binding = HIZ_OUT_COPY, r32f) uniform writeonly image2D oCopy; // level 0 (uCopySource only)
layout(binding = 1, r32f) uniform writeonly image2D oLevel1;
layout(binding = 2, r32f) uniform writeonly image2D oLevel2;
layout(binding = 3, r32f) uniform writeonly image2D oLevel3;
layout(binding = 4, r32f) uniform writeonly image2D oLevel4;
layout(binding = 5, r32f) uniform writeonly image2D oLevel5;
uniform int uSourceLevel;  // the level of uSource read
uniform ivec2 uSourceSize; // its size (not textureSize: see the llvmpipe note in ssr_trace)
uniform int uLevels;       // levels built above the source, 0..kMaxLevels
uniform bool uCopySource;  // also store the source into oCopy (the depth buffer into level 0)

shared float sEven[kMaxSpan * kMaxSpan];            // the source, then levels 2, 4
shared float sOdd[(kMaxSpan / 2) * (kMaxSpan / 2)]; // levels 1, 3, 5

// Size of the level `k` levels above the source, by the mip rule.
ivec2 levelSize(int k) {
    ivec2 s = uSourceSize;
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
    default: imageStore(oLevel5, p, vec4(v)); break;
    }
}

float readLevel(int k, int index) { return (k & 1) == 0 ? sEven[index] : sOdd[index]; }

void writeLevel(int k, int index, float v) {
    if ((k & 1) == 0) {
        sEven[index] = v;
    } else {
        sOdd[index] = v;
    }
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
            float d = texelFetch(uSource, p, uSourceLevel).r;
            sEven[y * count[0].x + x] = d;
            if (uCopySource) {
                imageStore(oCopy, p, vec4(d));
            }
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
                // Cover 3 texels on an axis when the level below is odd and this is its last.
                ivec2 extent = ivec2(2);
                for (int axis = 0; axis < 2; ++axis) {
                    if ((below[axis] & 1) == 1 && p[axis] == size[axis] - 1) {
                        extent[axis] = 3;
                    }
                }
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
}
