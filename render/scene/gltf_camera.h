#pragma once
// glTF cameras to CameraInfo (internal to render/scene). Perspective: 0 < yfov < pi, znear > 0,
// zfar absent (infinite) or above znear, aspectRatio absent or > 0. Orthographic: xmag and ymag
// finite and non-zero, 0 <= znear < zfar. Anything else is an error naming the camera.
// CameraInfo::node is left for the node pass to fill.

#include "render/scene/gltf_context.h"
#include "render/scene/scene.h"

#include <tiny_gltf.h>

namespace cliphud::gltf {

CameraInfo importCamera(const ImportContext& ctx, const tinygltf::Camera& camera,
                        std::size_t index);

} // namespace cliphud::gltf
