#pragma once

// projectAndClip with a double world position and matrix, computed in double throughout (the
// float result is rounded once at the end). Same contract as projectAndClip; a point whose clip
// coordinates overflow double is invalid. This is the "double" row of the accuracy/time table:
// correct for large worlds, but the caller must keep the whole camera chain in double.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "overlay/projection.h"

namespace cliphud {

ClipResult projectAndClipDouble(const glm::dvec3& world, const glm::dmat4& viewProj,
                                const Viewport& viewport, const ClipOptions& options = {});

} // namespace cliphud
