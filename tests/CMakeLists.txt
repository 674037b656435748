find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

set(CLIPHUD_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)

# Shared helpers: headless GL fixture, image comparison, glTF samples, running the binary.
add_library(cliphud_test_support STATIC
    support/bench_csv.cpp
    support/deform_samples.cpp
    support/compressed_samples.cpp
    support/gl_test.cpp
    support/gltf_samples.cpp
    support/import_doc.cpp
    support/material_spheres.cpp
    support/image_compare.cpp
    support/read_file.cpp
    support/run_command.cpp
)
target_include_directories(cliphud_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(cliphud_test_support PUBLIC
    CLIPHUD_TEST_OUTPUT_DIR="${CLIPHUD_TEST_OUTPUT_DIR}"
    CLIPHUD_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    CLIPHUD_EXE="$<TARGET_FILE:cliphud>")
target_link_libraries(cliphud_test_support PUBLIC
    cliphud_platform cliphud_appcore cliphud_frame GTest::gtest nlohmann_json::nlohmann_json
    cliphud_draco meshoptimizer::meshoptimizer)
cliphud_warnings(cliphud_test_support)

if(CLIPHUD_SANITIZE)
    # Preloaded into every process of the test run (Xvfb too), so it must not itself pull in
    # the sanitizer runtime.
    add_library(keep_libraries_loaded SHARED support/keep_libraries_loaded.c)
    target_compile_options(keep_libraries_loaded PRIVATE -fno-sanitize=all)
    target_link_options(keep_libraries_loaded PRIVATE -fno-sanitize=all)
endif()

# Preloaded by tests/app/missing_pieces_test.cpp to make a shared library look uninstalled.
add_library(hide_library SHARED support/hide_library.c)
target_compile_options(hide_library PRIVATE -fno-sanitize=all)
target_link_options(hide_library PRIVATE -fno-sanitize=all)

# Our tinygltf calls must reach libtinygltf, never the copy inside libdraco (CMakeLists.txt).
add_test(NAME draco_leaves_tinygltf_alone
         COMMAND sh -c "! nm -C --defined-only \"$1\" \"$2\" \"$3\" | grep 'tinygltf::TinyGLTF::Load'"
                 sh $<TARGET_FILE:cliphud> $<TARGET_FILE:test_render> $<TARGET_FILE:test_app>)

# Tests mirror the rooms: overlay (no GL), render (headless EGL), app (CLI and viewer end to end).
add_subdirectory(overlay)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(tracking)
add_subdirectory(bench)
add_subdirectory(fuzz)
add_subdirectory(soak)
add_subdirectory(road_scenes)
add_subdirectory(dev)

add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
