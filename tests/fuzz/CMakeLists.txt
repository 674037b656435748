# Fuzz targets, one per kind of untrusted input. Each source defines LLVMFuzzerTestOneInput and
# is built one of two ways: with libFuzzer in the clang fuzz build (CLIPHUD_FUZZ), or with
# replay_main.cpp in the normal builds, where a CTest feeds it the corpus in corpus/<target>/
# (seeds and every input that once crashed), so the GCC Release and ASan builds check those too.
set(CLIPHUD_FUZZ_TARGETS gltf draco meshopt path_file tracks_file feed_line settings hdr
    osi_message osi_datagrams osi_trace)
set(CLIPHUD_FUZZ_LIBS_gltf cliphud_render)
set(CLIPHUD_FUZZ_LIBS_draco cliphud_render)
set(CLIPHUD_FUZZ_LIBS_meshopt cliphud_render)
set(CLIPHUD_FUZZ_LIBS_path_file cliphud_appcore)
set(CLIPHUD_FUZZ_LIBS_tracks_file cliphud_appcore)
set(CLIPHUD_FUZZ_LIBS_feed_line cliphud_appcore)
set(CLIPHUD_FUZZ_LIBS_settings cliphud_render)
set(CLIPHUD_FUZZ_LIBS_hdr cliphud_appcore)
# Foxglove: SceneUpdate JSON, and the WebSocket protocol's messages through a session.
list(APPEND CLIPHUD_FUZZ_TARGETS foxglove_scene_update foxglove_ws)
set(CLIPHUD_FUZZ_LIBS_foxglove_scene_update cliphud_appcore)
set(CLIPHUD_FUZZ_LIBS_foxglove_ws cliphud_appcore)
set(CLIPHUD_FUZZ_LIBS_osi_message cliphud_appcore)
set(CLIPHUD_FUZZ_LIBS_osi_datagrams cliphud_appcore)
set(CLIPHUD_FUZZ_LIBS_osi_trace cliphud_appcore)
# `cliphud render --range FIRST:END`.
list(APPEND CLIPHUD_FUZZ_TARGETS frame_range)
set(CLIPHUD_FUZZ_LIBS_frame_range cliphud_appcore)

if(CLIPHUD_FUZZ)
    add_custom_target(fuzz)
endif()
foreach(name IN LISTS CLIPHUD_FUZZ_TARGETS)
    if(CLIPHUD_FUZZ)
        set(exe fuzz_${name})
        add_executable(${exe} fuzz_${name}.cpp)
        target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
        add_dependencies(fuzz ${exe})
    else()
        set(exe fuzz_replay_${name})
        add_executable(${exe} fuzz_${name}.cpp replay_main.cpp)
        add_test(NAME fuzz_corpus_${name}
                 COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
        set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS "fuzz")
    endif()
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${exe} PRIVATE ${CLIPHUD_FUZZ_LIBS_${name}})
    cliphud_warnings(${exe})
endforeach()

# The seeds of the draco and meshopt targets come from the encoders the tests use; run by hand
# (see make_compressed_seeds.cpp), never by CTest.
if(NOT CLIPHUD_FUZZ)
    add_executable(make_compressed_seeds make_compressed_seeds.cpp)
    target_include_directories(make_compressed_seeds PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(make_compressed_seeds PRIVATE cliphud_test_support)
    cliphud_warnings(make_compressed_seeds)
endif()
