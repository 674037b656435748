#pragma once
// Move-only owner of one OpenGL object name. Deleting needs the owning context to be current,
// which holds for every object the renderer makes: they live inside one context's lifetime.

#include <epoxy/gl.h>

#include <utility>

namespace cliphud::gl {

template <void (*Delete)(GLuint)> class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint name) : mName(name) {}
    ~Handle() { reset(); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : mName(std::exchange(other.mName, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            mName = std::exchange(other.mName, 0);
        }
        return *this;
    }

    GLuint get() const { return mName; }
    explicit operator bool() const { return mName != 0; }
    void reset() {
        if (mName != 0) {
            Delete(mName);
            mName = 0;
        }
    }

private:
    GLuint mName = 0;
};

namespace detail {
inline void deleteTexture(GLuint n) {
    glDeleteTextures(1, &n);
}
inline void deleteBuffer(GLuint n) {
    glDeleteBuffers(1, &n);
}
inline void deleteFramebuffer(GLuint n) {
    glDeleteFramebuffers(1, &n);
}
inline void deleteVertexArray(GLuint n) {
    glDeleteVertexArrays(1, &n);
}
inline void deleteProgram(GLuint n) {
    glDeleteProgram(n);
}
inline void deleteShader(GLuint n) {
    glDeleteShader(n);
}
inline void deleteSampler(GLuint n) {
    glDeleteSamplers(1, &n);
}
} // namespace detail

using TextureHandle = Handle<detail::deleteTexture>;
using BufferHandle = Handle<detail::deleteBuffer>;
using FramebufferHandle = Handle<detail::deleteFramebuffer>;
using VertexArrayHandle = Handle<detail::deleteVertexArray>;
using ProgramHandle = Handle<detail::deleteProgram>;
using ShaderHandle = Handle<detail::deleteShader>;
using SamplerHandle = Handle<detail::deleteSampler>;

} // namespace cliphud::gl
