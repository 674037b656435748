find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Tests mirror the rooms: overlay (no GL), render (headless EGL), app (CLI and viewer end to end).
add_subdirectory(overlay)
add_subdirectory(bench)
