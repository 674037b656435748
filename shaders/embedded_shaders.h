#pragma once
// The GLSL sources of shaders/, compiled into the binary by shaders/embed.cmake.
// Lookup is by file name ("forward.vert"); the table is fixed at build time.

#include <string_view>

namespace cliphud {

struct EmbeddedShader {
    const char* name;
    const char* source;
};

const EmbeddedShader* embeddedShadersBegin();
const EmbeddedShader* embeddedShadersEnd();

// The source of the named shader, or an empty view when there is none of that name.
inline std::string_view embeddedShader(std::string_view name) {
    for (const EmbeddedShader* s = embeddedShadersBegin(); s != embeddedShadersEnd(); ++s) {
        if (name == s->name) {
            return s->source;
        }
    }
    return {};
}

} // namespace cliphud
