#pragma once

// Large worlds: project relative to the camera so float only ever sees small numbers.
//
// A float world position 1e7 m from the origin is quantised to 1 m, and a float matrix that
// composes the camera's translation rounds it the same way, so the plain float path can be off by
// many pixels (and jitters) even though every step is "correct". Here the subtraction
// world - camera is done in double, the offset is rounded to float once (relative error 6e-8 of
// the distance to the camera, not of the distance to the origin), and the matrix holds only the
// camera's rotation and projection. tests/overlay checks a camera at 1e7 m stays within 0.5 px of
// a double reference while the plain float path does not.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>

#include "overlay/projection.h"

namespace cliphud {

// projection * view with the camera moved to the origin (the view's translation removed), built
// in double and rounded once. Pair it with cameraPosition(view).
glm::mat4 viewProjAtOrigin(const glm::dmat4& view, const glm::dmat4& projection);

// The eye position in world coordinates of a world-to-eye view matrix.
glm::dvec3 cameraPosition(const glm::dmat4& view);

ClipResult projectAndClipCameraRelative(const glm::dvec3& world, const glm::dvec3& camera,
                                        const glm::mat4& viewProjAtOrigin, const Viewport& viewport,
                                        const ClipOptions& options = {});

// world[i] - camera rounded to float, for feeding projectAndClipBatch with viewProjAtOrigin.
void toCameraRelative(const glm::dvec3* world, std::size_t count, const glm::dvec3& camera,
                      glm::vec3* out);

} // namespace cliphud
