# The HUD drawn from the marker layout through ImGui draw lists (ImGui core only: no backend, no
# GLFW, no GL), shared by the viewer, `cliphud render`, the tests and the benchmark.
add_library(cliphud_hud STATIC
    hud_draw.cpp
    hud_frame.cpp
    hud_settings.cpp
)
target_include_directories(cliphud_hud PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cliphud_hud PUBLIC cliphud_overlay cliphud_render PkgConfig::IMGUI)
cliphud_warnings(cliphud_hud)

# The HUD hooked into a frame: headless with its own ImGui context, or into the viewer's.
add_library(cliphud_hud_hook STATIC hud_hook.cpp)
target_link_libraries(cliphud_hud_hook PUBLIC cliphud_hud cliphud_platform)
cliphud_warnings(cliphud_hud_hook)
