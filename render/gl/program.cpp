#include "render/gl/program.h"

#include "render/gl/gl_error.h"
#include "shaders/embedded_shaders.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

#include <vector>

namespace cliphud::gl {
namespace {

std::string_view requireShader(std::string_view name) {
    std::string_view source = embeddedShader(name);
    if (source.empty()) {
        throw GlError("no embedded shader named '" + std::string(name) + "'");
    }
    return source;
}

std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    if (isProgram) {
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    } else {
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    }
    std::vector<char> log(std::size_t(length > 0 ? length : 1), '\0');
    if (isProgram) {
        glGetProgramInfoLog(object, GLsizei(log.size()), nullptr, log.data());
    } else {
        glGetShaderInfoLog(object, GLsizei(log.size()), nullptr, log.data());
    }
    std::string text(log.data());
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
        text.pop_back();
    }
    return text;
}

ProgramHandle link(std::initializer_list<GLuint> shaders, const std::string& label) {
    ProgramHandle program(glCreateProgram());
    for (GLuint s : shaders) {
        glAttachShader(program.get(), s);
    }
    glLinkProgram(program.get());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        throw GlError("linking " + label + " failed: " + infoLog(program.get(), true));
    }
    glObjectLabel(GL_PROGRAM, program.get(), GLsizei(label.size()), label.c_str());
    return program;
}

} // namespace

std::string withDefines(std::string_view source, const std::string& defines);

ShaderHandle compileShader(GLenum stage, std::string_view source, const std::string& label) {
    ShaderHandle shader(glCreateShader(stage));
    const char* text = source.data();
    GLint length = GLint(source.size());
    glShaderSource(shader.get(), 1, &text, &length);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        throw GlError("compiling " + label + " failed: " + infoLog(shader.get(), false));
    }
    return shader;
}

// GLSL has no #include: a line `#include "NAME"` is replaced by the embedded file NAME (the
// *_interface.h headers that C++ and GLSL share, and the .glsl pieces shaders share). Included
// files may include others; each file is pasted once per shader, so two pieces can both include
// the interface header they need (and a cycle ends instead of recursing).
std::string expandIncludes(std::string_view source, std::vector<std::string>& included) {
    std::string text;
    std::size_t pos = 0;
    while (pos < source.size()) {
        std::size_t eol = source.find('\n', pos);
        std::size_t end = eol == std::string_view::npos ? source.size() : eol + 1;
        std::string_view line = source.substr(pos, end - pos);
        constexpr std::string_view kInclude = "#include \"";
        if (line.substr(0, kInclude.size()) == kInclude) {
            std::size_t close = line.find('"', kInclude.size());
            std::string name(line.substr(kInclude.size(), close - kInclude.size()));
            if (std::find(included.begin(), included.end(), name) == included.end()) {
                included.push_back(name);
                text += expandIncludes(requireShader(name), included);
                text += '\n';
            }
        } else {
            text += line;
        }
        pos = end;
    }
    return text;
}

std::string expandIncludes(std::string_view source) {
    std::vector<std::string> included;
    return expandIncludes(source, included);
}

std::string withDefines(std::string_view source, const std::string& defines) {
    std::string text = expandIncludes(source);
    if (!defines.empty()) {
        std::size_t eol = text.find('\n');
        text.insert(eol == std::string::npos ? text.size() : eol + 1, defines);
    }
    return text;
}

Program Program::graphics(std::string_view vertexName, std::string_view fragmentName,
                          const std::string& fragmentDefines) {
    ShaderHandle vs = compileShader(GL_VERTEX_SHADER, expandIncludes(requireShader(vertexName)),
                                    std::string(vertexName));
    ShaderHandle fs =
        compileShader(GL_FRAGMENT_SHADER, withDefines(requireShader(fragmentName), fragmentDefines),
                      std::string(fragmentName));
    Program p;
    p.mHandle =
        link({vs.get(), fs.get()}, std::string(vertexName) + "+" + std::string(fragmentName));
    return p;
}

Program Program::compute(std::string_view computeName, const std::string& defines) {
    ShaderHandle cs =
        compileShader(GL_COMPUTE_SHADER, withDefines(requireShader(computeName), defines),
                      std::string(computeName));
    Program p;
    p.mHandle = link({cs.get()}, std::string(computeName));
    return p;
}

void Program::set(const char* u, int v) const {
    glProgramUniform1i(name(), location(u), v);
}
void Program::set(const char* u, float v) const {
    glProgramUniform1f(name(), location(u), v);
}
void Program::set(const char* u, const glm::vec2& v) const {
    glProgramUniform2fv(name(), location(u), 1, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::ivec2& v) const {
    glProgramUniform2i(name(), location(u), v.x, v.y);
}
void Program::set(const char* u, const glm::vec3& v) const {
    glProgramUniform3fv(name(), location(u), 1, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::vec4& v) const {
    glProgramUniform4fv(name(), location(u), 1, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::mat3& v) const {
    glProgramUniformMatrix3fv(name(), location(u), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(const char* u, const glm::mat4& v) const {
    glProgramUniformMatrix4fv(name(), location(u), 1, GL_FALSE, glm::value_ptr(v));
}

} // namespace cliphud::gl
