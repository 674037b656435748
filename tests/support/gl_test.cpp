#include "tests/support/gl_test.h"

#include "render/camera.h"
#include "render/gl/debug_output.h"

namespace cliphud::test {

EglContext& sharedContext() {
    // Leaked on purpose: destroying it in a static destructor races Mesa's own teardown.
    static EglContext* context = new EglContext(64, 64, true);
    return *context;
}

FrameInput defaultFrameInput(Scene& scene, GpuScene& gpu, const Settings& settings) {
    FrameInput in;
    in.scene = &scene;
    in.gpu = &gpu;
    in.camera = defaultCamera(scene);
    in.target = sharedContext().target();
    in.options = &settings.options();
    return in;
}

void GlTest::SetUp() {
    sharedContext();
    gl::checkErrors("before test");
    gl::resetErrorCount();
}

void GlTest::TearDown() {
    gl::checkErrors("after test");
    EXPECT_EQ(gl::errorCount(), 0) << "OpenGL reported errors during this test (see the log)";
    gl::resetErrorCount();
}

} // namespace cliphud::test
