#pragma once
// The viewer's window: GLFW with an OpenGL 4.5 core (debug) context, drawing straight into the
// back buffer. Only app/ sees GLFW; the renderer gets a RenderTarget like any other.

#include "app/platform/gl_context.h"

#include <string>

struct GLFWwindow;

namespace cliphud {

class GlfwWindow final : public GlContext {
public:
    GlfwWindow(const std::string& title, int width, int height, bool debug = true);
    ~GlfwWindow() override;
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    RenderTarget target() const override;
    void present() override;
    std::string description() const override;

    GLFWwindow* handle() const { return mWindow; }
    bool shouldClose() const;
    void requestClose();
    void setVsync(bool on);
    bool vsync() const { return mVsync; }

private:
    GLFWwindow* mWindow = nullptr;
    bool mVsync = true;
};

} // namespace cliphud
