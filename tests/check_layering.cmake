# Enforces the rooms' doors by reading #include lines (run with cmake -DROOT=... -P):
#   overlay/  GLM and the standard library only: no GL, no ImGui, no GLFW, no other room;
#   render/   no GLFW, no ImGui backends, nothing from app/;
#   GLFW and the ImGui backends appear only under app/.
set(violations "")
function(check_room room pattern why)
    file(GLOB_RECURSE files ${ROOT}/${room}/*.h ${ROOT}/${room}/*.cpp)
    foreach(f IN LISTS files)
        file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include")
        foreach(line IN LISTS lines)
            if(line MATCHES "${pattern}")
                file(RELATIVE_PATH rel ${ROOT} ${f})
                list(APPEND violations "${rel}: '${line}' (${why})")
            endif()
        endforeach()
    endforeach()
    set(violations "${violations}" PARENT_SCOPE)
endfunction()

check_room(overlay "epoxy|GL/|GLFW|imgui|tiny_gltf|stb_|\"render/|\"app/|<render/|<app/"
           "overlay is GLM-only math")
check_room(render "GLFW|backends/imgui_impl|\"app/|<app/" "render never knows the window")
check_room(shaders "GLFW|imgui|\"app/|\"render/" "shaders only embed GLSL")

# Settings are read as typed members (render/options.h), never by key: outside the settings room
# (render/settings*) no code reads or writes a setting by a literal dotted key; --set, path
# events and the bench grid pass KEY=VALUE text through Settings::assign.
foreach(room app render overlay)
    file(GLOB_RECURSE files ${ROOT}/${room}/*.h ${ROOT}/${room}/*.cpp)
    foreach(f IN LISTS files)
        if(f MATCHES "/render/settings[^/]*$")
            continue()
        endif()
        file(STRINGS ${f} lines REGEX
             "(get(Bool|Int|Float|Choice)|[.>](number|text|setNumber|set))[ \t]*\\([ \t]*\"[A-Za-z]+\\.")
        foreach(line IN LISTS lines)
            file(RELATIVE_PATH rel ${ROOT} ${f})
            string(STRIP "${line}" line)
            list(APPEND violations "${rel}: '${line}' (read the typed option, not the key)")
        endforeach()
    endforeach()
endforeach()

if(violations)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "layering violations:\n  ${text}")
endif()
message(STATUS "layering ok")
