#include "render/gl/debug_output.h"

#include "render/log.h"

#include <epoxy/gl.h>

#include <atomic>
#include <string>

namespace cliphud::gl {
namespace {

std::atomic<int> gErrors{0};

const char* errorName(GLenum e) {
    switch (e) {
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW:
        return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
        return "GL_STACK_UNDERFLOW";
    default:
        return "unknown GL error";
    }
}

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void* /*user*/) {
    std::string text = "GL: " + std::string(message, length >= 0 ? std::size_t(length) : 0) +
                       " (id " + std::to_string(id) + ")";
    // Compile errors come back as GlError from Program with the full log; they are not API misuse.
    if (type == GL_DEBUG_TYPE_ERROR && source != GL_DEBUG_SOURCE_SHADER_COMPILER) {
        ++gErrors;
        logMessage(LogLevel::Error, text);
    } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
        logMessage(LogLevel::Warning, text);
    } else {
        logMessage(LogLevel::Debug, text);
    }
}

} // namespace

bool installDebugOutput() {
    if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) {
        return false;
    }
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous, so a logged error appears next to the call that made it.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    return true;
}

int errorCount() {
    return gErrors.load();
}
void resetErrorCount() {
    gErrors = 0;
}

int checkErrors(const char* where) {
    int drained = 0;
    // Bounded: a lost context can return an error forever.
    for (GLenum e = glGetError(); e != GL_NO_ERROR && drained < 64; e = glGetError()) {
        ++drained;
        logMessage(LogLevel::Error, std::string(errorName(e)) + " at " + where);
    }
    gErrors += drained;
    return drained;
}

std::string contextDescription() {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return str(GL_RENDERER) + " | OpenGL " + str(GL_VERSION) + " | " + str(GL_VENDOR);
}

} // namespace cliphud::gl
