#pragma once
// Key events in the order they happened, between two drains. The viewer's one-shot keys read
// these instead of ImGui's io.KeysDown: a tap shorter than a frame puts its press and its
// release into one glfwPollEvents, and state read once a frame never sees that key down.
//
// Attached to a window, the queue is that window's GLFW key callback (and its user pointer).
// Construct it after the window and before ImGui_ImplGlfw_InitForOpenGL(window, true): ImGui's
// backend then keeps it as the previous callback and calls it before updating its own state.
// Destroy it after ImGui's backend shut down (which puts this callback back) and before the
// window, which is what declaring it between the two does.

#include <vector>

struct GLFWwindow;

namespace cliphud {

struct KeyEvent {
    int key = 0;    // GLFW_KEY_*
    int action = 0; // GLFW_PRESS, GLFW_REPEAT or GLFW_RELEASE
};

class KeyEventQueue {
public:
    KeyEventQueue() = default; // not attached: events come only through push() (tests)
    explicit KeyEventQueue(GLFWwindow* window);
    ~KeyEventQueue();
    KeyEventQueue(const KeyEventQueue&) = delete;
    KeyEventQueue& operator=(const KeyEventQueue&) = delete;

    void push(const KeyEvent& event) { mEvents.push_back(event); }
    // Everything pushed since the last drain, oldest first; the queue is empty afterwards.
    std::vector<KeyEvent> drain();

private:
    GLFWwindow* mWindow = nullptr;
    std::vector<KeyEvent> mEvents;
};

} // namespace cliphud
