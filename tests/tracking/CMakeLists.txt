# Tracked-object sources (app/tracking): scene tracks, tracks files, the live feed and its
# queue and reader thread, the registry, and --tracks/--feed through the cliphud binary.
add_executable(test_tracking
    ego_camera_cli_test.cpp
    feed_line_property_test.cpp
    feed_line_test.cpp
    feed_reader_test.cpp
    timed_feed_cli_test.cpp
    timed_feed_test.cpp
    tracked_objects_test.cpp
    tracking_cli_test.cpp
    tracks_file_test.cpp
    update_queue_test.cpp
)
target_link_libraries(test_tracking PRIVATE cliphud_test_support GTest::gtest_main)
add_dependencies(test_tracking cliphud)
target_compile_definitions(test_tracking PRIVATE CLIPHUD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cliphud_warnings(test_tracking)
gtest_discover_tests(test_tracking DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "app")

# Foxglove: SceneUpdate JSON and the WebSocket protocol without a socket, and the client and
# `cliphud render --feed ws://...` against a real server (scripts/node/foxglove_scene_server.mjs,
# npm @foxglove/ws-protocol, which `./dev.sh install` puts into build/node).
add_executable(test_foxglove
    foxglove_cli_test.cpp
    foxglove_client_test.cpp
    foxglove_scene_update_test.cpp
    foxglove_ws_protocol_test.cpp
)
target_link_libraries(test_foxglove PRIVATE cliphud_test_support GTest::gtest_main)
add_dependencies(test_foxglove cliphud)
target_compile_definitions(test_foxglove PRIVATE CLIPHUD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cliphud_warnings(test_foxglove)
gtest_discover_tests(test_foxglove DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "app")

# ASAM OSI (app/tracking/osi): messages encoded with the generated classes of our subset, esmini's
# UDP chunks, trace files, the --feed options and the camera riding the host vehicle.
add_executable(test_osi
    ego_camera_test.cpp
    osi_datagrams_test.cpp
    osi_feed_spec_test.cpp
    osi_message_test.cpp
    osi_trace_test.cpp
)
target_link_libraries(test_osi PRIVATE cliphud_appcore cliphud_viewer cliphud_osi_proto
                      GTest::gtest_main)
target_include_directories(test_osi PRIVATE ${PROJECT_SOURCE_DIR})
cliphud_warnings(test_osi)
gtest_discover_tests(test_osi DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "app")
