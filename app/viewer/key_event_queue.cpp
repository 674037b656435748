#include "app/viewer/key_event_queue.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>

namespace cliphud {
namespace {

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
    auto* queue = static_cast<KeyEventQueue*>(glfwGetWindowUserPointer(window));
    if (queue != nullptr) {
        queue->push({key, action});
    }
}

} // namespace

KeyEventQueue::KeyEventQueue(GLFWwindow* window) : mWindow(window) {
    if (glfwGetWindowUserPointer(window) != nullptr) {
        // GLFW keeps one pointer per window; a second owner would read this queue as its own.
        throw std::logic_error("KeyEventQueue: the window's user pointer is already taken");
    }
    if (GLFWkeyfun previous = glfwSetKeyCallback(window, onKey); previous != nullptr) {
        glfwSetKeyCallback(window, previous);
        throw std::logic_error("KeyEventQueue: attach before ImGui's backend installs its own "
                               "key callback, so that it calls this one");
    }
    glfwSetWindowUserPointer(window, this);
}

KeyEventQueue::~KeyEventQueue() {
    if (mWindow != nullptr) {
        glfwSetKeyCallback(mWindow, nullptr);
        glfwSetWindowUserPointer(mWindow, nullptr);
    }
}

std::vector<KeyEvent> KeyEventQueue::drain() {
    std::vector<KeyEvent> events;
    events.swap(mEvents);
    return events;
}

} // namespace cliphud
