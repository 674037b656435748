#pragma once
// The road scenes cliphud ships, assets/scenes/wet_road.gltf and dry_road.gltf (written by
// scripts/make_road_scenes.cpp), imported from the copies embedded in the binary by the same
// glTF importer as any file: the built-in scene is exactly what opening the file gives (only
// an extension this build ignores is a debug note, not a warning). The wet road is the default
// scene (a two-lane road at dusk after rain, traffic on a 20 s loop, tracked objects, the driver's
// camera); the dry road is the same with no reflective material; the night road is the wet road
// at night (street lamps, headlights and tail lights, lit windows, a driven camera, bloom).

#include "render/scene/gltf_import.h"
#include "render/scene/scene.h"

namespace cliphud {

enum class RoadScene { Wet, Dry, Night };

// The embedded file's bytes, named "wet_road.gltf (built in)" (or dry_road, night_road), with a
// reader for the road.bin (and night_road.bin) it refers to; set `scene` and `strict` before
// importing.
GltfSource roadSceneSource(RoadScene which);

Scene wetRoadScene();
Scene dryRoadScene();
Scene nightRoadScene();

} // namespace cliphud
