#pragma once
// A linked GLSL program built from shaders embedded in the binary (see shaders/). Compile and
// link failures throw GlError carrying the shader's name and the driver's log.

#include "render/gl/handle.h"

#include <glm/glm.hpp>

#include <string>
#include <string_view>

namespace cliphud::gl {

class Program {
public:
    Program() = default;
    // `fragmentDefines` go after the fragment shader's #version line.
    static Program graphics(std::string_view vertexName, std::string_view fragmentName,
                            const std::string& fragmentDefines = {});
    // `defines` ("#define X 1\n" lines) go right after the #version line, for shader variants.
    static Program compute(std::string_view computeName, const std::string& defines = {});

    GLuint name() const { return mHandle.get(); }
    void use() const { glUseProgram(mHandle.get()); }

    // Unknown uniforms are ignored (location -1), as GL does: the optimiser may drop them.
    void set(const char* uniform, int value) const;
    void set(const char* uniform, float value) const;
    void set(const char* uniform, const glm::vec2& value) const;
    void set(const char* uniform, const glm::ivec2& value) const;
    void set(const char* uniform, const glm::vec3& value) const;
    void set(const char* uniform, const glm::vec4& value) const;
    void set(const char* uniform, const glm::mat3& value) const;
    void set(const char* uniform, const glm::mat4& value) const;

private:
    GLint location(const char* uniform) const { return glGetUniformLocation(name(), uniform); }
    ProgramHandle mHandle;
};

// Compiles one shader from source; exposed for tests that feed broken GLSL.
ShaderHandle compileShader(GLenum stage, std::string_view source, const std::string& label);

} // namespace cliphud::gl
