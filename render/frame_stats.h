#pragma once
// What one frame did: the passes the graph ran or culled (with why and how long), the clock
// that timed them, the targets that were alive and the memory they held. Written per frame by
// `cliphud render --stats`, shown in the viewer's Stats panel.

#include "render/graph/frame_graph.h"

#include <string>
#include <vector>

namespace cliphud {

struct FrameStats {
    int frame = 0;
    double sceneSeconds = 0.0;
    int width = 0;
    int height = 0;
    std::string clock; // empty when not timed
    std::vector<PassRecord> passes;
    std::vector<TargetRecord> targets; // transient targets that a running pass used
    std::size_t transientPeakBytes = 0;
    std::size_t poolBytes = 0;    // render-target memory held after the frame
    std::size_t textureBytes = 0; // scene textures
    // The prefiltered environment's textures (0 with env.source=none); the BRDF table apart.
    std::size_t environmentBytes = 0;
    // The shadow maps (cascade array, spot atlas) and their records; all 0 when no light casts.
    std::size_t shadowBytes = 0;
    int shadowTextures = 0;
    int shadowViews = 0;      // cascades and spot tiles drawn
    int spotsWithoutTile = 0; // casting spot lights in view that a full atlas left out
    int drawsVisible = 0;
    int drawsCulled = 0;
    // EXT_mesh_gpu_instancing: copies the visible instanced draws drew, and the instance
    // buffer's size; both 0 in a scene without instances.
    long instancesDrawn = 0;
    std::size_t instanceBytes = 0;
    // Triangles the camera's view drew (every instance counted), and MSFT_lod: the objects (and
    // instances) with levels, those drawn coarser than their finest and those too small to draw;
    // all 0 in a scene without levels.
    long trianglesDrawn = 0;
    long lodObjects = 0;
    long lodCoarser = 0;
    long lodHidden = 0;
    // The punctual lights' buffer, and the light-cull pass's cluster grid and index list (0
    // when it did not run); light-cluster pairs the last frame's cull had no room for.
    int lightCount = 0;
    std::size_t lightBufferBytes = 0;
    std::size_t clusterBufferBytes = 0;
    std::size_t clusterIndicesDropped = 0;
    // The deform pass's work (all zero when it did not run): draws and vertices it moved, and
    // the vertex, joint, weight and delta buffers that skinning and morphing hold.
    int deformedDraws = 0;
    std::size_t deformedVertices = 0;
    std::size_t deformBufferBytes = 0;
};

} // namespace cliphud
