# Every GLSL file here is embedded into the binary at build time, so cliphud runs from any directory.
# *_interface.h: constants shared by the C++ and the GLSL (bindings, define values), included by
# both; the shader loader expands `#include "NAME"` from this table.
file(GLOB CLIPHUD_SHADER_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/*.comp ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl
     ${CMAKE_CURRENT_SOURCE_DIR}/*_interface.h)
# A list cannot pass through COMMAND intact (";" splits arguments): join it with "|".
string(REPLACE ";" "|" CLIPHUD_SHADER_LIST "${CLIPHUD_SHADER_FILES}")
set(CLIPHUD_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
    OUTPUT ${CLIPHUD_SHADERS_CPP}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CLIPHUD_SHADERS_CPP} "-DINPUTS=${CLIPHUD_SHADER_LIST}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${CLIPHUD_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
add_library(cliphud_shaders STATIC ${CLIPHUD_SHADERS_CPP})
target_include_directories(cliphud_shaders PUBLIC ${PROJECT_SOURCE_DIR})
cliphud_warnings(cliphud_shaders)
