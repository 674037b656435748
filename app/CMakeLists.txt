# app: the executables. The only code that includes GLFW and the ImGui backends, parses the
# command line or touches the user's files.

# The HUD drawing (ImGui draw lists from the marker layout).
add_subdirectory(hud)

# Context providers, shared with the GL tests and benchmarks.
add_library(cliphud_platform STATIC
    platform/egl_context.cpp
    platform/glfw_window.cpp
    platform/headless_imgui.cpp
)
target_include_directories(cliphud_platform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cliphud_platform PUBLIC cliphud_render glfw PkgConfig::EPOXY PkgConfig::IMGUI
                      ${CMAKE_DL_LIBS})
cliphud_warnings(cliphud_platform)

# Command line and file I/O, shared with the app tests.
add_library(cliphud_appcore STATIC
    bench/image_metrics.cpp
    bench/pareto.cpp
    cli/command_line.cpp
    cli/environment_choice.cpp
    cli/progress_bar.cpp
    cli/scene_choice.cpp
    cli/setting_overrides.cpp
    io/file_bytes.cpp
    io/hdr_file.cpp
    io/markers_file.cpp
    io/path_file.cpp
    io/png_file.cpp
    io/scene_file.cpp
    io/stats_file.cpp
    io/video_file.cpp
    tracking/feed_line.cpp
    tracking/feed_reader.cpp
    tracking/feed_recorder.cpp
    tracking/feed_replay.cpp
    tracking/feed_spec.cpp
    tracking/foxglove/foxglove_client.cpp
    tracking/foxglove/scene_update.cpp
    tracking/osi/osi_message.cpp
    tracking/rate_limit.cpp
    tracking/scene_tracks.cpp
    tracking/track_json.cpp
    tracking/tracked_objects.cpp
    tracking/tracking_sources.cpp
    tracking/tracks_file.cpp
    tracking/update_queue.cpp
)
target_include_directories(cliphud_appcore PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(cliphud_appcore PUBLIC cliphud_render cliphud_overlay Threads::Threads
                      PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json)
cliphud_warnings(cliphud_appcore)

# One frame assembled in one place (scene, GPU scene, renderer, tracking, HUD, clock), for the
# commands, the soak test and the GL tests.
add_library(cliphud_frame STATIC frame/frame_session.cpp)
target_link_libraries(cliphud_frame PUBLIC cliphud_hud_hook cliphud_appcore cliphud_render)
cliphud_warnings(cliphud_frame)

# The viewer's camera and path state without ImGui or GLFW, shared with the app tests.
add_library(cliphud_viewer STATIC
    viewer/fly_camera.cpp
    viewer/path_session.cpp
)
target_include_directories(cliphud_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cliphud_viewer PUBLIC cliphud_render)
cliphud_warnings(cliphud_viewer)

# The viewer's keys: the hotkey table, the key event queue it drains and the camera controls
# (fly mode's held keys). GLFW and ImGui state, no window of their own; shared with the app tests.
add_library(cliphud_viewer_input STATIC
    viewer/camera_controls.cpp
    viewer/hotkeys.cpp
    viewer/key_event_queue.cpp
)
target_include_directories(cliphud_viewer_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cliphud_viewer_input PUBLIC cliphud_viewer cliphud_overlay glfw
                      PkgConfig::IMGUI)
cliphud_warnings(cliphud_viewer_input)

add_executable(cliphud
    main.cpp
    bench/bench_report.cpp
    bench/report_files.cpp
    bench/ibl_bench.cpp
    bench/ibl_report.cpp
    bench/light_bench.cpp
    bench/light_report.cpp
    bench/shadow_bench.cpp
    bench/shadow_report.cpp
    bench/ssr_bench.cpp
    bench/tracking_bench.cpp
    bench/tracking_report.cpp
    commands/bench_command.cpp
    commands/bench_ibl_command.cpp
    commands/bench_lights_command.cpp
    commands/bench_shadows_command.cpp
    commands/bench_tracking_command.cpp
    commands/info_command.cpp
    commands/render_command.cpp
    commands/view_command.cpp
    gui/path_panel.cpp
    gui/scene_choice_panel.cpp
    gui/settings_panel.cpp
    gui/tracked_objects_panel.cpp
    gui/viewer_panel.cpp
    viewer/view_options.cpp
)
target_compile_definitions(cliphud PRIVATE CLIPHUD_VERSION="${PROJECT_VERSION}")
target_link_libraries(cliphud PRIVATE nlohmann_json::nlohmann_json cliphud_viewer_input cliphud_viewer
                      cliphud_appcore cliphud_platform cliphud_overlay cliphud_hud cliphud_hud_hook
                      cliphud_frame
                      PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
cliphud_warnings(cliphud)
