#pragma once
// A camera animated in a glTF file (a camera node, or one of its parents, moved by an
// animation, as Blender exports camera moves) as a camera path: the node's world pose sampled
// on the scene clock, the same way the renderer animates the scene, so the path can be played,
// scrubbed, edited and saved like any other.

#include "render/path/camera_path.h"
#include "render/scene/scene.h"

#include <optional>

namespace cliphud {

// True when an animation channel moves the node of camera `camera` or one of its parents.
bool sceneCameraIsAnimated(const Scene& scene, int camera);

// The first animated camera of the scene, or -1.
int firstAnimatedCamera(const Scene& scene);

// The path of camera `camera`, sampled `samplesPerSecond` times a second over the longest
// animation that moves it, looping like the scene's animations; empty when nothing moves it.
std::optional<CameraPath> pathFromSceneCamera(const Scene& scene, int camera,
                                              double samplesPerSecond = 30.0);

} // namespace cliphud
