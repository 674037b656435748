# Benchmarks (Google Benchmark). Numbers come from running bench_projection by hand in a Release
# build; CTest only checks that it runs: the 4096-point cases, a millisecond each, never failing
# on speed.
add_executable(bench_projection bench_projection.cpp)
target_link_libraries(bench_projection PRIVATE cliphud_overlay benchmark::benchmark)
cliphud_warnings(bench_projection)
add_test(NAME bench_projection_smoke
         COMMAND bench_projection --benchmark_min_time=0.001 --benchmark_filter=4096)
set_tests_properties(bench_projection_smoke PROPERTIES TIMEOUT 120 LABELS bench)

# One HUD frame on the CPU (layout and draw-list building) for 10^3 to 10^5 objects.
add_executable(bench_hud bench_hud.cpp)
target_link_libraries(bench_hud PRIVATE cliphud_hud benchmark::benchmark)
cliphud_warnings(bench_hud)
add_test(NAME bench_hud_smoke
         COMMAND bench_hud --benchmark_min_time=0.001 --benchmark_filter=/1000$)
set_tests_properties(bench_hud_smoke PROPERTIES TIMEOUT 120 LABELS bench)

# Tracked-object sources: feed-line parsing, registry updates, per-frame node following.
add_executable(bench_tracking bench_tracking.cpp)
target_link_libraries(bench_tracking PRIVATE cliphud_appcore benchmark::benchmark)
cliphud_warnings(bench_tracking)
add_test(NAME bench_tracking_smoke
         COMMAND bench_tracking --benchmark_min_time=0.001 --benchmark_filter=/1000$|Parse)
set_tests_properties(bench_tracking_smoke PROPERTIES TIMEOUT 120 LABELS bench)

# `cliphud bench ibl` on a tiny sweep: its files, and that its measurement behaves (more specular
# samples, less error against the Monte Carlo reference).
add_executable(test_bench_ibl bench_ibl_test.cpp)
target_link_libraries(test_bench_ibl PRIVATE cliphud_test_support GTest::gtest_main)
add_dependencies(test_bench_ibl cliphud)
cliphud_warnings(test_bench_ibl)
gtest_discover_tests(test_bench_ibl DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "bench" TIMEOUT 600)

# `cliphud bench shadows` on a tiny sweep: its files, and that a larger map comes closer to the
# ray-cast reference.
add_executable(test_bench_shadows bench_shadows_test.cpp)
target_link_libraries(test_bench_shadows PRIVATE cliphud_test_support GTest::gtest_main)
add_dependencies(test_bench_shadows cliphud)
cliphud_warnings(test_bench_shadows)
gtest_discover_tests(test_bench_shadows DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "bench" TIMEOUT 600)

# `cliphud bench lights` at a tiny size: its files, its rows, and the clustered image equal to
# the plain loop's.
add_executable(test_bench_lights bench_lights_test.cpp)
target_link_libraries(test_bench_lights PRIVATE cliphud_test_support GTest::gtest_main)
add_dependencies(test_bench_lights cliphud)
cliphud_warnings(test_bench_lights)
gtest_discover_tests(test_bench_lights DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "bench" TIMEOUT 600)

# `cliphud bench tracking` on the 20 Hz feed: its files, its rows, and that a delay of one
# sample interval interpolates where no delay extrapolates.
add_executable(test_bench_tracking bench_tracking_test.cpp)
target_link_libraries(test_bench_tracking PRIVATE cliphud_test_support GTest::gtest_main)
add_dependencies(test_bench_tracking cliphud)
cliphud_warnings(test_bench_tracking)
gtest_discover_tests(test_bench_tracking DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "bench" TIMEOUT 300)

# `cliphud bench frame` at a tiny size: a row per configuration, each with its passes, the HUD,
# MSAA and night passes only where they belong.
add_executable(test_bench_frame bench_frame_test.cpp)
target_link_libraries(test_bench_frame PRIVATE cliphud_test_support GTest::gtest_main)
add_dependencies(test_bench_frame cliphud)
cliphud_warnings(test_bench_frame)
gtest_discover_tests(test_bench_frame DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "bench" TIMEOUT 600)
