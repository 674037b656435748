// The headless context and the GL error plumbing that every other GL test relies on.

#include "render/gl/debug_output.h"
#include "render/gl/gl_error.h"
#include "render/gl/program.h"
#include "render/gl/readback.h"
#include "tests/support/gl_test.h"

#include <epoxy/gl.h>

namespace cliphud::test {
namespace {

class GlContextTest : public GlTest {};

TEST_F(GlContextTest, IsCoreProfile45) {
    sharedContext();
    GLint major = 0;
    GLint minor = 0;
    GLint mask = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_GE(major * 10 + minor, 45);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_NE(sharedContext().description().find("EGL"), std::string::npos);
}

TEST_F(GlContextTest, ClearReadsBackInPictureOrder) {
    EglContext& ctx = sharedContext();
    ctx.resize(4, 2);
    RenderTarget t = ctx.target();
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(1, 0, 0, 1);
    glScissor(0, 0, 4, 2);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0, 0, 1, 1);
    glScissor(0, 1, 4, 1); // GL row 1 is the top row of the picture
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    Image img = gl::readPixels(t.framebuffer, t.width, t.height);
    EXPECT_EQ(img.at(0, 0)[2], 255); // top row blue
    EXPECT_EQ(img.at(0, 0)[0], 0);
    EXPECT_EQ(img.at(3, 1)[0], 255); // bottom row red
}

TEST_F(GlContextTest, DebugOutputCountsErrors) {
    gl::resetErrorCount();
    glBindTexture(GL_TEXTURE_2D, 0xFFFFFFu); // not a name from glGenTextures: an error in core
    gl::checkErrors("provoked error");
    EXPECT_GE(gl::errorCount(), 1);
    gl::resetErrorCount(); // this error was wanted; TearDown must not fail on it
}

TEST_F(GlContextTest, ShaderCompileErrorNamesTheShader) {
    try {
        gl::compileShader(GL_FRAGMENT_SHADER, "#version 450 core\nvoid main() { oops; }\n",
                          "broken.frag");
        FAIL() << "a broken shader compiled";
    } catch (const gl::GlError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.frag"), std::string::npos) << e.what();
    }
}

TEST_F(GlContextTest, EveryEmbeddedProgramLinks) {
    EXPECT_NO_THROW(gl::Program::graphics("forward.vert", "forward.frag"));
    EXPECT_NO_THROW(gl::Program::graphics("fullscreen.vert", "sky.frag"));
    EXPECT_NO_THROW(gl::Program::compute("tonemap.comp"));
    EXPECT_THROW(gl::Program::compute("no_such_shader.comp"), gl::GlError);
}

} // namespace
} // namespace cliphud::test
