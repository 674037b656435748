cmake_minimum_required(VERSION 3.25)
project(cliphud VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the user asks otherwise: users run the viewer and benchmarks from this tree.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CLIPHUD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLIPHUD_NATIVE "Tune for this CPU (-march=native); for benchmarks only, not portable" OFF)
option(CLIPHUD_BUILD_TESTS "Build the tests and benchmarks" ON)
# libFuzzer targets (tests/fuzz): clang only, in a build dir of their own (see README, Reliability).
option(CLIPHUD_FUZZ "Build the libFuzzer targets (clang; use a separate build dir)" OFF)

if(CLIPHUD_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(CLIPHUD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "CLIPHUD_FUZZ needs clang: configure with CC=clang CXX=clang++")
    endif()
    # Coverage and sanitizers in all our code the targets link; only the targets link libFuzzer.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(CLIPHUD_NATIVE)
    add_compile_options(-march=native)
endif()

# Warnings are errors in our own code only; third-party headers come in as SYSTEM includes.
function(cliphud_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
endfunction()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED CONFIG)
find_package(glfw3 3.3 REQUIRED CONFIG)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
# Compressed glTF geometry: KHR_draco_mesh_compression and EXT_meshopt_compression decoders.
find_package(draco REQUIRED CONFIG)
find_package(meshoptimizer REQUIRED CONFIG)
# Debian's libdraco carries a tinygltf of its own (its glTF transcoder), of another version and
# struct layout. Wherever the linker meets it before libtinygltf, our tinygltf calls bind to it
# and corrupt memory. So the decoder is linked statically (only the members it needs come in)
# and every link line names libtinygltf before it: TinyGLTF is made to depend on draco, which
# CMake then always puts after it. tests/CMakeLists.txt checks no tinygltf of draco's is linked.
set_property(TARGET TinyGLTF::TinyGLTF APPEND PROPERTY INTERFACE_LINK_LIBRARIES
             draco::draco_static)
add_library(cliphud_draco INTERFACE)
target_link_libraries(cliphud_draco INTERFACE TinyGLTF::TinyGLTF draco::draco_static)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_subdirectory(overlay)
add_subdirectory(shaders)
add_subdirectory(assets)
add_subdirectory(scripts)
add_subdirectory(render)
add_subdirectory(app)

if(CLIPHUD_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
elseif(CLIPHUD_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
