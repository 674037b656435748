#pragma once
// GoogleTest fixture for GL tests: one headless EGL context for the whole test binary, and a
// check after every test that OpenGL reported no error (debug callback or glGetError).

#include "app/platform/egl_context.h"
#include "render/renderer.h"
#include "render/settings.h"

#include <gtest/gtest.h>

#include <memory>

namespace cliphud::test {

// The shared context; created on first use and kept until the process exits.
EglContext& sharedContext();

// The frame most GL tests draw: `scene` from its default camera into the shared context, with
// `settings` (kept by pointer: it must outlive the render) and nothing else set.
FrameInput defaultFrameInput(Scene& scene, GpuScene& gpu, const Settings& settings);

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

} // namespace cliphud::test
