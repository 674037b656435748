# render: the OpenGL 4.5 core renderer. Draws into a framebuffer of whatever context is current;
# never includes GLFW or the ImGui backends.
add_library(cliphud_render STATIC
    log.cpp
    camera.cpp
    orbit_camera.cpp
    view_framing.cpp
    printable.cpp
    frame_plan.cpp
    frustum.cpp
    renderer.cpp
    settings.cpp
    settings_table.cpp
    gl/buffer.cpp
    gl/debug_output.cpp
    gl/framebuffer.cpp
    gl/program.cpp
    gl/readback.cpp
    gl/texture.cpp
    graph/frame_graph.cpp
    graph/pass_timer.cpp
    graph/target_pool.cpp
    graph/texture_desc.cpp
    passes/deform_pass.cpp
    passes/forward_pass.cpp
    passes/hiz_pyramid.cpp
    passes/occlusion_pass.cpp
    path/camera_path.cpp
    path/default_drive.cpp
    path/easing.cpp
    path/path_events.cpp
    path/path_playback.cpp
    path/scene_camera_path.cpp
    path/spline.cpp
    passes/screen_passes.cpp
    passes/ssr_pass.cpp
    scene/animation.cpp
    scene/deformation.cpp
    scene/gltf_accessor.cpp
    scene/gltf_animation.cpp
    scene/gltf_camera.cpp
    scene/gltf_context.cpp
    scene/gltf_draco.cpp
    scene/gltf_extension_json.cpp
    scene/gltf_extras.cpp
    scene/gltf_glb.cpp
    scene/gltf_image.cpp
    scene/gltf_import.cpp
    scene/gltf_light.cpp
    scene/gltf_loader_prepass.cpp
    scene/gltf_material.cpp
    scene/gltf_instancing.cpp
    scene/gltf_mesh.cpp
    scene/gltf_morph.cpp
    scene/gltf_meshopt.cpp
    scene/gltf_node.cpp
    scene/gltf_tangents.cpp
    scene/gltf_variants.cpp
    scene/gltf_skin.cpp
    scene/gpu_deformation.cpp
    scene/gpu_scene.cpp
    scene/mikktspace.cpp
    scene/road_scenes.cpp
    scene/scene.cpp
)
target_include_directories(cliphud_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cliphud_render
    PUBLIC glm::glm PkgConfig::EPOXY
    PRIVATE cliphud_shaders cliphud_assets TinyGLTF::TinyGLTF PkgConfig::STB nlohmann_json::nlohmann_json
            cliphud_draco meshoptimizer::meshoptimizer)
cliphud_warnings(cliphud_render)
