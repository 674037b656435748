# The cliphud binary end to end: command line, headless rendering, and the viewer under Xvfb.
add_executable(test_app
    bad_file_messages_test.cpp
    bench_metrics_test.cpp
    temporal_metrics_test.cpp
    cli_test.cpp
    compression_info_test.cpp
    hud_render_test.cpp
    instancing_info_test.cpp
    material_extensions_info_test.cpp
    missing_pieces_test.cpp
    scene_choice_cli_test.cpp
    strict_test.cpp
    command_line_test.cpp
    deform_cli_test.cpp
    env_file_test.cpp
    path_file_test.cpp
    path_render_test.cpp
    render_range_test.cpp
    road_scenes_cli_test.cpp
    night_road_cli_test.cpp
    ssr_accuracy_test.cpp
    street_scene_test.cpp
    view_settings_cli_test.cpp
    viewer_hotkeys_test.cpp
    viewer_path_test.cpp
    viewer_smoke_test.cpp
)
target_link_libraries(test_app PRIVATE cliphud_test_support cliphud_viewer GTest::gtest_main
                      PkgConfig::STB)
add_dependencies(test_app cliphud hide_library make_street)
target_compile_definitions(test_app PRIVATE CLIPHUD_HIDE_LIBRARY_SO="$<TARGET_FILE:hide_library>"
                                            CLIPHUD_MAKE_STREET="$<TARGET_FILE:make_street>")
cliphud_warnings(test_app)
gtest_discover_tests(test_app DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "app")

# The HUD's draw-list geometry, built on the CPU: ImGui context and font atlas, no GL.
add_executable(test_hud hud_draw_test.cpp hud_boxes_test.cpp)
target_link_libraries(test_hud PRIVATE cliphud_hud GTest::gtest_main)
cliphud_warnings(test_hud)
gtest_discover_tests(test_hud DISCOVERY_TIMEOUT 60)

# The --markers file's lines (app/io/markers_file.h), written from a real marker layout.
add_executable(test_markers_file markers_file_test.cpp)
target_link_libraries(test_markers_file PRIVATE cliphud_appcore nlohmann_json::nlohmann_json
                      GTest::gtest_main)
cliphud_warnings(test_markers_file)
gtest_discover_tests(test_markers_file DISCOVERY_TIMEOUT 60)

# README.md's settings and hotkeys tables are generated from `cliphud info --settings` and
# `cliphud view --help` by scripts/readme_tables.py; this fails, printing the diff, when a row
# differs (rerun the script after changing a setting or a hotkey). Skipped (77) without python3.
add_test(NAME readme_tables
         COMMAND sh -c "command -v python3 >/dev/null || exit 77 && exec python3 \"$@\"" sh
                 ${CMAKE_SOURCE_DIR}/scripts/readme_tables.py --check
                 --cliphud $<TARGET_FILE:cliphud> --readme ${CMAKE_SOURCE_DIR}/README.md)
set_tests_properties(readme_tables PROPERTIES LABELS "app" SKIP_RETURN_CODE 77)

# The hotkey table and its key event queue, fed synthetic GLFW events: no window, no GL.
add_executable(test_hotkeys hotkeys_test.cpp)
target_link_libraries(test_hotkeys PRIVATE cliphud_viewer_input GTest::gtest_main)
cliphud_warnings(test_hotkeys)
gtest_discover_tests(test_hotkeys DISCOVERY_TIMEOUT 60)

# The checkout may lie anywhere: under a 0700 folder, on a path with spaces.
add_test(NAME CheckoutAnywhere.UnreadablePreload
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/unreadable_preload_test.sh $<TARGET_FILE:test_app>
                 $<TARGET_FILE:hide_library>)
set_tests_properties(CheckoutAnywhere.UnreadablePreload PROPERTIES LABELS "app" SKIP_RETURN_CODE 77)
add_test(NAME CheckoutAnywhere.PrivateFolderWithSpaces
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/checkout_anywhere_test.sh $<TARGET_FILE:cliphud>
                 ${PROJECT_SOURCE_DIR}/assets/paths/default_drive.json)
set_tests_properties(CheckoutAnywhere.PrivateFolderWithSpaces PROPERTIES LABELS "app")
