# The soak run (README: Reliability): cliphud_soak renders the road scene with SSR and the HUD
# for many frames and fails if GL errors appear or memory or GL objects grow. CTest runs a short
# form; the full 10,000 frames is `build/release/tests/soak/cliphud_soak`.
add_executable(cliphud_soak soak.cpp)
target_include_directories(cliphud_soak PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cliphud_soak PRIVATE cliphud_platform cliphud_appcore cliphud_frame
                      PkgConfig::IMGUI)
cliphud_warnings(cliphud_soak)
set(CLIPHUD_SOAK_ARGS --frames 400 --warmup 150 --size 160x90)
if(CLIPHUD_SANITIZE)
    # ASan holds freed memory in quarantine (up to 256 MiB), so resident memory grows by design
    # there; GL errors and GL objects are still checked, and LeakSanitizer checks the heap.
    list(APPEND CLIPHUD_SOAK_ARGS --rss-slack-mib 1024)
endif()
add_test(NAME soak_short COMMAND cliphud_soak ${CLIPHUD_SOAK_ARGS})
set_tests_properties(soak_short PROPERTIES LABELS "soak;gl" TIMEOUT 600)
# The same run with one texture leaked per frame must fail: the check can see a leak.
add_test(NAME soak_detects_leak
         COMMAND cliphud_soak --frames 200 --warmup 100 --size 160x90 --inject-leak)
set_tests_properties(soak_detects_leak PROPERTIES LABELS "soak;gl"
                     PASS_REGULAR_EXPRESSION "live textures grew after warm-up")

# The live feed under load (issue 17): 1,000 objects at 100 Hz as JSON lines over UDP into
# TrackingSources with a 60 Hz frame loop; fails if any line that was sent is not received and
# applied. The full minute is `build/release/tests/soak/feed_load --seconds 60` (numbers in
# assets/bench/feed_load.md). CTest runs two seconds of a fifth of the objects, and counts the
# datagrams the kernel drops (a CI machine's other load can starve the reader thread) without
# failing on them: every line that reached the reader must still be applied, and the count of
# lines must close.
add_executable(feed_load feed_load.cpp)
target_link_libraries(feed_load PRIVATE cliphud_appcore)
cliphud_warnings(feed_load)
set(CLIPHUD_FEED_LOAD_ARGS --seconds 2 --objects 200 --tolerate-kernel-drops)
add_test(NAME feed_load_short COMMAND feed_load ${CLIPHUD_FEED_LOAD_ARGS})
set_tests_properties(feed_load_short PROPERTIES LABELS "soak" TIMEOUT 120)
