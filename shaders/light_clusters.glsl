// Which lights the forward pass loops over (include after punctual_lights.glsl). Without
// clusters (uClustered false: the light-cull pass does not run, or this view has none) every
// light, 0 to uLightCount. With them: the directional lights (the first uDirectionalCount
// entries of the index list, never culled), then the point and spot lights of the pixel's
// cluster (shaders/light_cull.comp), found from the pixel (window coordinates, as
// gl_FragCoord.xy) and the view depth.
#include "light_cluster_interface.h"

uniform bool uClustered;
uniform ivec3 uClusterGrid;
uniform vec2 uClusterDepth; // view depth of the first slice's front and the last one's back
uniform vec2 uClusterViewport;
uniform int uDirectionalCount;

layout(std430, binding = LIGHT_CLUSTER_GRID) readonly buffer LightClusterGrid {
    uvec4 uClusterHeader;
    uvec2 uClusterCells[];
};
layout(std430, binding = LIGHT_CLUSTER_INDICES) readonly buffer LightClusterIndices {
    uint uClusterIndices[];
};

struct LightLoop {
    int count;       // lights to visit
    int first;       // the cluster's run in the index list
    int directional; // how many of them come first, from the head of the list
};

// `viewDepth`: the pixel's distance in front of the camera along the view axis.
LightLoop lightLoop(vec2 pixel, float viewDepth) {
    if (!uClustered) {
        return LightLoop(uLightCount, 0, 0);
    }
    float t = uOrthographic ? (viewDepth - uClusterDepth.x) / (uClusterDepth.y - uClusterDepth.x)
                            : log(max(viewDepth, 1e-20) / uClusterDepth.x) /
                                  log(uClusterDepth.y / uClusterDepth.x);
    if (viewDepth > uClusterDepth.y) {
        return LightLoop(uDirectionalCount, 0, uDirectionalCount); // no culled light reaches
    }
    ivec2 tile = clamp(ivec2(pixel * vec2(uClusterGrid.xy) / uClusterViewport),
                       ivec2(0), uClusterGrid.xy - 1);
    int slice = clamp(int(t * float(uClusterGrid.z)), 0, uClusterGrid.z - 1);
    uvec2 cell = uClusterCells[(slice * uClusterGrid.y + tile.y) * uClusterGrid.x + tile.x];
    return LightLoop(uDirectionalCount + int(cell.y), int(cell.x), uDirectionalCount);
}

// The light index of the loop's k-th visit.
int lightLoopIndex(LightLoop loop, int k) {
    if (!uClustered) {
        return k;
    }
    return int(uClusterIndices[k < loop.directional ? k : loop.first + k - loop.directional]);
}
