# overlay: pure math and layout for the HUD. GLM only: no GL, no ImGui, no GLFW.
add_library(cliphud_overlay STATIC
    projection.cpp
)
target_include_directories(cliphud_overlay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cliphud_overlay PUBLIC glm::glm)
cliphud_warnings(cliphud_overlay)
