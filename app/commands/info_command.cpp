// `cliphud info [SCENE]`: what a scene holds, without needing a GPU.

#include "app/cli/command_line.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "app/io/scene_file.h"

#include <glm/glm.hpp>

#include <cstdio>
#include <optional>

namespace cliphud {

int runInfo(const std::vector<std::string>& args) {
    CommandLine cl("cliphud info", "[SCENE]",
                   "Prints what a scene holds: nodes, meshes, materials, cameras and bounds.\n"
                   "Without SCENE, describes the built-in road scene.",
                   {}, 1);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    std::optional<std::string> path;
    if (!cl.positionals().empty()) {
        path = cl.positionals()[0];
    }
    Scene scene = loadScene(path);
    std::size_t primitives = 0;
    for (const Mesh& m : scene.meshes) {
        primitives += m.primitives.size();
    }
    std::printf("scene: %s\n", scene.name.c_str());
    std::printf("nodes: %zu\n", scene.nodes.size());
    std::printf("meshes: %zu (%zu primitives, %zu triangles drawn)\n", scene.meshes.size(),
                primitives, scene.triangleCount());
    std::printf("materials: %zu\n", scene.materials.size());
    for (const Material& m : scene.materials) {
        std::printf("  %-16s base (%.2f %.2f %.2f %.2f) metallic %.2f roughness %.2f\n",
                    m.name.empty() ? "(unnamed)" : m.name.c_str(), m.baseColor.r, m.baseColor.g,
                    m.baseColor.b, m.baseColor.a, m.metallic, m.roughness);
    }
    std::printf("cameras: %zu\n", scene.cameras.size());
    for (const CameraInfo& c : scene.cameras) {
        std::printf("  %-16s %s yfov %.1f deg, near %g, far %s%s\n",
                    c.name.empty() ? "(unnamed)" : c.name.c_str(),
                    c.perspective ? "perspective" : "orthographic", glm::degrees(c.yfov),
                    double(c.zNear), c.zFar > 0.0f ? std::to_string(c.zFar).c_str() : "infinite",
                    c.node < 0 ? " (not placed by any node)" : "");
    }
    Bounds b = scene.bounds();
    if (b.empty) {
        std::printf("bounds: empty\n");
    } else {
        std::printf("bounds: (%.2f %.2f %.2f) to (%.2f %.2f %.2f)\n", b.min.x, b.min.y, b.min.z,
                    b.max.x, b.max.y, b.max.z);
    }
    return kExitOk;
}

} // namespace cliphud
