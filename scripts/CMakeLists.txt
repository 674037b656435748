# Generators of checked-in files. make_road_scenes writes assets/scenes/ (see its header);
# `cmake --build build/release --target road_scenes` rewrites them there from the source.
add_executable(make_road_scenes make_road_scenes.cpp)
target_link_libraries(make_road_scenes PRIVATE glm::glm nlohmann_json::nlohmann_json)
cliphud_warnings(make_road_scenes)
add_custom_target(road_scenes
    COMMAND make_road_scenes ${PROJECT_SOURCE_DIR}/assets/scenes
    COMMENT "Writing assets/scenes/ (wet_road.gltf, dry_road.gltf, night_road.gltf, road.bin, night_road.bin)"
    VERBATIM)

# make_street writes a street of the size users have (a kilometre of road, hundreds of
# buildings, thousands of vehicles and lamps) as one .glb; nothing of it is checked in.
#   build/release/scripts/make_street out/street.glb
add_executable(make_street make_street.cpp)
target_link_libraries(make_street PRIVATE glm::glm nlohmann_json::nlohmann_json)
cliphud_warnings(make_street)
