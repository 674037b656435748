# overlay: pure math and layout for the HUD. GLM only: no GL, no ImGui, no GLFW.
add_library(cliphud_overlay STATIC
    box_bounds.cpp
    camera_relative.cpp
    clock_offset.cpp
    hysteresis.cpp
    marker_layout.cpp
    motion_track.cpp
    projection.cpp
    projection_batch.cpp
    projection_double.cpp
    projection_baseline.cpp
)
# The repository root, so includes read "overlay/projection.h" whichever project adds us.
target_include_directories(cliphud_overlay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cliphud_overlay PUBLIC glm::glm)
cliphud_warnings(cliphud_overlay)
# No FMA contraction: the scalar and the vectorised batch code must round identically.
# No errno from sqrt and no FP trap semantics (GCC will not if-convert a multiply that "could
# trap"), so the branch-free batch loop vectorises. NaN and Inf semantics are untouched: never
# -ffast-math, which would delete the finiteness checks.
target_compile_options(cliphud_overlay PRIVATE -ffp-contract=off -fno-math-errno -fno-trapping-math)
# The batch loop carries "#pragma omp simd"; -fopenmp-simd honours it without the OpenMP runtime.
# GCC 12 if-converts the loop body only at -O3, so that file gets -O3 in every optimised build.
# Clang does not vectorise this loop (it reports so, which -Werror would make fatal); it still
# builds and gives the same results, only slower.
set_source_files_properties(projection_batch.cpp PROPERTIES COMPILE_OPTIONS
    "-fopenmp-simd;$<$<NOT:$<CONFIG:Debug>>:-O3>;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
