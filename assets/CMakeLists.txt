# Asset files embedded into the binary at build time, as shaders/ does for GLSL: the road scenes
# (written by scripts/make_road_scenes.cpp), so `cliphud` with no SCENE opens the wet road from
# any folder, through the same glTF importer as a file on disk.
set(CLIPHUD_ASSET_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/scenes/wet_road.gltf
    ${CMAKE_CURRENT_SOURCE_DIR}/scenes/dry_road.gltf
    ${CMAKE_CURRENT_SOURCE_DIR}/scenes/night_road.gltf
    ${CMAKE_CURRENT_SOURCE_DIR}/scenes/road.bin
    ${CMAKE_CURRENT_SOURCE_DIR}/scenes/night_road.bin)
# A list cannot pass through COMMAND intact (";" splits arguments): join it with "|".
string(REPLACE ";" "|" CLIPHUD_ASSET_LIST "${CLIPHUD_ASSET_FILES}")
set(CLIPHUD_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets_data.cpp)
add_custom_command(
    OUTPUT ${CLIPHUD_ASSETS_CPP}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CLIPHUD_ASSETS_CPP} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
            "-DINPUTS=${CLIPHUD_ASSET_LIST}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${CLIPHUD_ASSET_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    COMMENT "Embedding assets"
    VERBATIM)
add_library(cliphud_assets STATIC embedded_assets.cpp ${CLIPHUD_ASSETS_CPP})
target_include_directories(cliphud_assets PUBLIC ${PROJECT_SOURCE_DIR})
cliphud_warnings(cliphud_assets)
