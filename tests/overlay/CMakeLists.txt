# Overlay tests: pure math, no GL. The hard cases, the property tests (>= 10^6 random and
# adversarial points, fixed seed) and the batch and hysteresis helpers.
add_executable(test_overlay
    batch_test.cpp
    box_bounds_test.cpp
    box_marker_layout_test.cpp
    camera_relative_test.cpp
    clock_offset_test.cpp
    hard_cases_test.cpp
    hysteresis_test.cpp
    marker_layout_test.cpp
    motion_track_test.cpp
    orthographic_test.cpp
    property_test.cpp
)
target_link_libraries(test_overlay PRIVATE cliphud_overlay GTest::gtest_main)
cliphud_warnings(test_overlay)
# Sanitizer builds run several times slower: fewer property points there, 10^6 otherwise.
if(CLIPHUD_SANITIZE)
    target_compile_definitions(test_overlay PRIVATE CLIPHUD_PROPERTY_POINTS=250000)
endif()
gtest_discover_tests(test_overlay DISCOVERY_TIMEOUT 60)
