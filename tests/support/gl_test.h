#pragma once
// GoogleTest fixture for GL tests: one headless EGL context for the whole test binary, and a
// check after every test that OpenGL reported no error (debug callback or glGetError).

#include "app/frame/frame_session.h"
#include "app/platform/egl_context.h"
#include "render/renderer.h"
#include "render/settings.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace cliphud::test {

// The shared context; created on first use and kept until the process exits.
EglContext& sharedContext();

// A frame session on `scene` with no tracked objects, as the GL tests step it.
std::unique_ptr<FrameSession> testSession(Scene scene);

// The view most GL tests draw: the session's scene from its default camera into the shared
// context, with `settings` (kept by pointer: it must outlive the draw) and nothing else set.
FrameView defaultView(const FrameSession& session, const Settings& settings);

// A 2 x 2 m quad in the z = 0 plane, counter-clockwise (front) seen from +z, normal +z, every
// vertex coloured `colour`, on one node scaled by `scale`, with `material` (none: the glTF
// default, single-sided).
Scene quadScene(const glm::vec3& scale = glm::vec3(1.0f), const glm::vec4& colour = glm::vec4(1.0f),
                const Material* material = nullptr);

// The HDR colour (forward pass output, RGBA floats, rows from the bottom) of a size x size view
// of `scene` from (0, 0, 3) looking at the origin, default settings.
std::vector<float> frontHdrImage(Scene scene, int size);

// frontHdrImage's colour at the centre.
glm::vec4 centreColour(Scene scene, int size = 32);

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

} // namespace cliphud::test
