#include "app/platform/glfw_window.h"

// epoxy must come before GLFW, and GLFW must not pull in a GL header of its own.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "render/gl/debug_output.h"
#include "render/log.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace cliphud {
namespace {

std::string gLastGlfwError;

void onGlfwError(int code, const char* text) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%05x", unsigned(code)); // as glfw3.h writes them
    gLastGlfwError = std::string(text ? text : "") + " (GLFW error " + hex + ")";
    logMessage(LogLevel::Debug, "GLFW: " + gLastGlfwError);
}

} // namespace

GlfwWindow::GlfwWindow(const std::string& title, int width, int height, bool debug) {
    glfwSetErrorCallback(onGlfwError);
    if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr) {
        throw PlatformError("cannot open a window: no display (DISPLAY is not set); "
                            "use 'cliphud render --out DIR' to render without one");
    }
    if (!glfwInit()) {
        throw PlatformError("cannot open a window: " + gLastGlfwError);
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    mWindow = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (mWindow == nullptr) {
        std::string why = gLastGlfwError;
        glfwTerminate();
        throw PlatformError("cannot create an OpenGL 4.5 core window: " + why);
    }
    glfwMakeContextCurrent(mWindow);
    setVsync(true);
    if (debug) {
        gl::installDebugOutput();
    }
}

GlfwWindow::~GlfwWindow() {
    if (mWindow != nullptr) {
        glfwDestroyWindow(mWindow);
    }
    glfwTerminate();
}

RenderTarget GlfwWindow::target() const {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(mWindow, &w, &h);
    return {0, w, h};
}

void GlfwWindow::present() {
    glfwSwapBuffers(mWindow);
}

std::string GlfwWindow::description() const {
    return "GLFW window | " + gl::contextDescription();
}

bool GlfwWindow::shouldClose() const {
    return glfwWindowShouldClose(mWindow) != 0;
}

void GlfwWindow::requestClose() {
    glfwSetWindowShouldClose(mWindow, GLFW_TRUE);
}

void GlfwWindow::setVsync(bool on) {
    mVsync = on;
    glfwSwapInterval(on ? 1 : 0);
}

} // namespace cliphud
