# The road scenes in assets/scenes/ (see scripts/make_road_scenes.cpp): they are exactly what the
# generator writes, and the Khronos glTF validator finds no error and no warning in them.
add_test(NAME road_scenes_reproducible
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:make_road_scenes>
                 -DCHECKED_IN=${PROJECT_SOURCE_DIR}/assets/scenes
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reproducible.cmake)
set_tests_properties(road_scenes_reproducible PROPERTIES LABELS "scenes")

# The validator is an npm package that `./dev.sh install` puts into build/node; without node or
# the package the test fails, saying how to install them, rather than passing unchecked.
find_program(CLIPHUD_NODE node)
if(CLIPHUD_NODE)
    # A small street from scripts/make_street, written here and validated.
    add_test(NAME street_validate
             COMMAND sh -c "\"$1\" --length 150 --buildings 12 --vehicles 40 --lamps 24 \"$2\" >/dev/null && exec \"$3\" \"$4\" \"$2\""
                     sh $<TARGET_FILE:make_street> ${CMAKE_CURRENT_BINARY_DIR}/street_small.glb
                     ${CLIPHUD_NODE} ${PROJECT_SOURCE_DIR}/scripts/validate_gltf.mjs)
    set_tests_properties(street_validate PROPERTIES LABELS "scenes")
    add_test(NAME road_scenes_validate
             COMMAND ${CLIPHUD_NODE} ${PROJECT_SOURCE_DIR}/scripts/validate_gltf.mjs
                     ${PROJECT_SOURCE_DIR}/assets/scenes/wet_road.gltf
                     ${PROJECT_SOURCE_DIR}/assets/scenes/dry_road.gltf
                     ${PROJECT_SOURCE_DIR}/assets/scenes/night_road.gltf)
else()
    add_test(NAME road_scenes_validate
             COMMAND sh -c "echo 'road_scenes_validate: node is not installed (CMake found none): run ./dev.sh install, then configure again' >&2; exit 1")
endif()
set_tests_properties(road_scenes_validate PROPERTIES LABELS "scenes")
