#include "tests/support/gl_test.h"

#include "render/camera.h"
#include "render/gl/debug_output.h"

namespace cliphud::test {

EglContext& sharedContext() {
    // Leaked on purpose: destroying it in a static destructor races Mesa's own teardown.
    static EglContext* context = new EglContext(64, 64, true);
    return *context;
}

std::unique_ptr<FrameSession> testSession(Scene scene) {
    return std::make_unique<FrameSession>(std::move(scene), HudHook::Mode::Headless);
}

FrameView defaultView(const FrameSession& session, const Settings& settings) {
    return {defaultCamera(session.scene()), sharedContext().target(), &settings.options()};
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
