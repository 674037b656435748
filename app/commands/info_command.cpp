// `cliphud info [SCENE]`: what a scene holds, without needing a GPU.

#include "app/cli/command_line.h"
#include "app/cli/environment_choice.h"
#include "app/cli/scene_choice.h"
#include "app/cli/setting_overrides.h"
#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "app/io/path_file.h"
#include "app/io/scene_file.h"
#include "render/path/path_playback.h"
#include "render/frame_plan.h"
#include "render/settings.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace cliphud {
namespace {

// ", transmission 1.00 (thickness 0.5, ior 1.50, attenuation to (0.90 0.50 0.20) in 0.8)" for a
// transmissive material (KHR_materials_transmission, _volume), empty for others.
std::string transmissionNote(const Material& m) {
    const Transmission& t = m.transmission;
    if (!t.transmits()) {
        return {};
    }
    char buf[200];
    const std::string volume = t.thickness > 0.0f
                                   ? "thickness " + formatSettingNumber(double(t.thickness))
                                   : "thin-walled";
    int n = std::snprintf(buf, sizeof buf, ", transmission %.2f (%s, ior %.2f", double(t.factor),
                          volume.c_str(), double(m.ior));
    if (std::isfinite(t.attenuationDistance) && n > 0 && std::size_t(n) < sizeof buf) {
        n += std::snprintf(buf + n, sizeof buf - std::size_t(n),
                           ", attenuation to (%.2f %.2f %.2f) in %g", double(t.attenuationColour.r),
                           double(t.attenuationColour.g), double(t.attenuationColour.b),
                           double(t.attenuationDistance));
    }
    return std::string(buf) + ")";
}

// The skins (joints, nodes skinned) and morph targets (targets per mesh, what they move).
void printSkinsAndMorphs(const Scene& scene) {
    std::printf("skins: %zu\n", scene.skins.size());
    for (std::size_t i = 0; i < scene.skins.size(); ++i) {
        const Skin& skin = scene.skins[i];
        std::size_t users = 0;
        for (const Node& n : scene.nodes) {
            users += n.skin == int(i) ? 1 : 0;
        }
        std::printf("  %-16s %zu joints, skins %zu node%s\n",
                    skin.name.empty() ? "(unnamed)" : skin.name.c_str(), skin.joints.size(), users,
                    users == 1 ? "" : "s");
    }
    std::size_t morphed = 0;
    for (const Mesh& m : scene.meshes) {
        morphed += m.targetCount() > 0 ? 1 : 0;
    }
    std::printf("morph targets: %zu mesh%s\n", morphed, morphed == 1 ? "" : "es");
    for (const Mesh& m : scene.meshes) {
        if (m.targetCount() == 0) {
            continue;
        }
        bool moves[3] = {false, false, false};
        for (const Primitive& p : m.primitives) {
            for (const MorphTarget& t : p.targets) {
                moves[0] = moves[0] || !t.position.empty();
                moves[1] = moves[1] || !t.normal.empty();
                moves[2] = moves[2] || !t.tangent.empty();
            }
        }
        std::string what;
        const char* names[3] = {"POSITION", "NORMAL", "TANGENT"};
        for (int a = 0; a < 3; ++a) {
            if (moves[a]) {
                what += (what.empty() ? "" : ", ") + std::string(names[a]);
            }
        }
        std::printf("  %-16s %zu targets (%s)\n", m.name.empty() ? "(unnamed)" : m.name.c_str(),
                    m.targetCount(), what.empty() ? "moving nothing" : what.c_str());
    }
}

} // namespace

int runInfo(const std::vector<std::string>& args) {
    CommandLine cl(
        "cliphud info", "[SCENE]",
        "Prints what a scene holds (scenes, nodes, meshes, materials, cameras, animations,\n"
        "variants, skins, morph targets, bounds) and the passes it calls for, and why. Without "
        "SCENE, describes the\n"
        "built-in road scene.",
        withEnvironmentOption(withSceneChoiceOptions(
            {{"set", "KEY=VALUE", "change a setting before planning the passes (repeatable)"},
             {"settings", "", "list every setting: key, default, range, what it trades"},
             {"path", "PATH",
              "also describe a camera path (as render --path takes it): its length and the "
              "frames a render of it takes"},
             {"fps", "N", "with --path: frames per second of the render (default 30)"}})),
        1);
    cl.parse(args);
    if (cl.helpRequested()) {
        std::fputs(cl.help().c_str(), stdout);
        return kExitOk;
    }
    if (cl.has("settings")) {
        Settings defaults;
        for (const SettingSpec& spec : settingSpecs()) {
            std::string range;
            char buf[64];
            if (spec.type == SettingType::Bool) {
                range = "true|false";
            } else if (!spec.choices.empty()) {
                for (const std::string& c : spec.choices) {
                    range += (range.empty() ? "" : "|") + c;
                }
            } else {
                std::snprintf(buf, sizeof buf, "%g..%g", spec.minimum, spec.maximum);
                range = buf;
            }
            std::printf("%-22s %-8s %-20s %s%s\n", spec.key.c_str(),
                        defaults.text(spec.key).c_str(), range.c_str(),
                        spec.comparisonOnly ? "(comparison only: --set and bench, not the panel) "
                                            : "",
                        spec.help.c_str());
        }
        return kExitOk;
    }
    Settings settings;
    applySettingOverrides(settings, cl.values("set"));
    applyAnimationOption(cl, settings);
    const std::shared_ptr<const FloatImage> environment = applyEnvironmentOption(cl, settings);
    std::optional<std::string> path;
    if (!cl.positionals().empty()) {
        path = cl.positionals()[0];
    }
    Scene scene = loadScene(path, sceneLoadOptions(cl));
    applyVariantOption(cl, scene, settings);
    checkSceneChoices(scene, settings.options());
    scene.selectVariant(settings.options().scene.variant);
    // The path is read before anything is printed: a bad one is the only line.
    if (cl.has("fps") && !cl.has("path")) {
        throw UsageError("cliphud info: --fps counts the frames of a --path; there is none");
    }
    const int fps = parseInt("fps", cl.valueOr("fps", "30"), 1, 1000);
    std::optional<PathPlayback> playback;
    if (cl.has("path")) {
        playback.emplace(resolvePath(cl.value("path"), scene));
    }
    std::size_t primitives = 0;
    for (const Mesh& m : scene.meshes) {
        primitives += m.primitives.size();
    }
    std::printf("scene: %s\n", scene.name.c_str());
    if (!scene.fileScenes.empty()) {
        std::printf("scenes: %zu (showing %d)\n", scene.fileScenes.size(), scene.fileScene);
        for (std::size_t i = 0; i < scene.fileScenes.size(); ++i) {
            const SceneEntry& e = scene.fileScenes[i];
            std::printf("  %zu %-16s %zu nodes%s%s\n", i,
                        e.name.empty() ? "(unnamed)" : e.name.c_str(), e.nodes,
                        int(i) == scene.defaultFileScene ? ", default" : "",
                        int(i) == scene.fileScene ? ", shown" : "");
        }
    }
    std::printf("nodes: %zu\n", scene.nodes.size());
    std::printf("meshes: %zu (%zu primitives, %zu triangles drawn)\n", scene.meshes.size(),
                primitives, scene.triangleCount());
    if (scene.instancedNodeCount() > 0) {
        std::printf("instancing: %zu node%s, %zu instances (EXT_mesh_gpu_instancing)\n",
                    scene.instancedNodeCount(), scene.instancedNodeCount() == 1 ? "" : "s",
                    scene.instanceCount());
        for (const Node& n : scene.nodes) {
            if (n.mesh < 0 || n.instances.empty() || n.lodLevel > 0) {
                continue;
            }
            const auto mirrored =
                std::count_if(n.instances.begin(), n.instances.end(), [](const glm::mat4& m) {
                    return glm::determinant(glm::mat3(m)) < 0.0f;
                });
            std::printf("  %-16s mesh %d: %zu instances%s\n",
                        n.name.empty() ? "(unnamed)" : n.name.c_str(), n.mesh, n.instances.size(),
                        mirrored > 0 ? (" (" + std::to_string(mirrored) + " mirrored)").c_str()
                                     : "");
        }
    }
    if (!scene.lodGroups.empty()) {
        std::size_t levels = 0, hinted = 0;
        for (const LodGroup& g : scene.lodGroups) {
            levels += g.levels.size();
            hinted += g.coverage.empty() ? 0 : 1;
        }
        std::printf("levels of detail: %zu object%s, %zu levels (MSFT_lod); ",
                    scene.lodGroups.size(), scene.lodGroups.size() == 1 ? "" : "s", levels);
        if (!settings.options().render.lod) {
            std::printf("render.lod=off: every object at its finest\n");
        } else if (hinted == 0) {
            std::printf("no MSFT_screencoverage hints: every object at its finest\n");
        } else {
            std::printf("chosen each frame from screen coverage (x%g)%s\n",
                        double(settings.options().render.lodScale),
                        hinted < scene.lodGroups.size()
                            ? (", " + std::to_string(scene.lodGroups.size() - hinted) +
                               " without hints at their finest")
                                  .c_str()
                            : "");
        }
        for (const LodGroup& g : scene.lodGroups) {
            const Node& finest = scene.nodes[std::size_t(g.levels[0])];
            std::string text;
            for (std::size_t k = 0; k < g.levels.size(); ++k) {
                const Node& level = scene.nodes[std::size_t(g.levels[k])];
                text +=
                    (k ? ", " : "") + std::to_string(k) + ": mesh " + std::to_string(level.mesh);
                if (k < g.coverage.size()) {
                    char c[32];
                    std::snprintf(c, sizeof c, " down to %g", double(g.coverage[k]));
                    text += c;
                }
            }
            std::printf("  %-16s %s\n", finest.name.empty() ? "(unnamed)" : finest.name.c_str(),
                        text.c_str());
        }
    }
    std::string compression;
    auto addCompression = [&](const std::string& text) {
        compression += (compression.empty() ? "" : ", ") + text;
    };
    auto plural = [](std::size_t n, const char* one) {
        return std::to_string(n) + " " + one + (n == 1 ? "" : "s");
    };
    if (scene.compression.dracoPrimitives > 0) {
        addCompression("KHR_draco_mesh_compression (" +
                       plural(scene.compression.dracoPrimitives, "primitive") + ")");
    }
    if (scene.compression.meshoptViews > 0) {
        addCompression("EXT_meshopt_compression (" +
                       plural(scene.compression.meshoptViews, "buffer view") + ")");
    }
    if (scene.compression.quantized) {
        addCompression("KHR_mesh_quantization");
    }
    std::printf("compression: %s\n", compression.empty() ? "none" : compression.c_str());
    std::printf("materials: %zu\n", scene.materials.size());
    for (const Material& m : scene.materials) {
        std::string extensions;
        for (const std::string& name : materialExtensions(m)) {
            extensions += (extensions.empty() ? "; " : ", ") + name;
        }
        std::printf("  %-16s base (%.2f %.2f %.2f %.2f) metallic %.2f roughness %.2f%s%s\n",
                    m.name.empty() ? "(unnamed)" : m.name.c_str(), m.baseColor.r, m.baseColor.g,
                    m.baseColor.b, m.baseColor.a, m.metallic, m.roughness, extensions.c_str(),
                    transmissionNote(m).c_str());
    }
    std::printf("cameras: %zu\n", scene.cameras.size());
    for (const CameraInfo& c : scene.cameras) {
        char far[32] = "infinite";
        if (c.zFar > 0.0f) {
            std::snprintf(far, sizeof far, "%g", double(c.zFar));
        }
        if (c.perspective) {
            std::printf("  %-16s perspective yfov %.1f deg, near %g, far %s%s\n",
                        c.name.empty() ? "(unnamed)" : c.name.c_str(), glm::degrees(c.yfov),
                        double(c.zNear), far, c.node < 0 ? " (not placed by any node)" : "");
        } else {
            std::printf("  %-16s orthographic xmag %g, ymag %g, near %g, far %s%s\n",
                        c.name.empty() ? "(unnamed)" : c.name.c_str(), double(c.xmag),
                        double(c.ymag), double(c.zNear), far,
                        c.node < 0 ? " (not placed by any node)" : "");
        }
    }
    Bounds b = scene.bounds();
    if (b.empty) {
        std::printf("bounds: empty\n");
    } else {
        std::printf("bounds: (%.2f %.2f %.2f) to (%.2f %.2f %.2f)\n", b.min.x, b.min.y, b.min.z,
                    b.max.x, b.max.y, b.max.z);
    }
    std::size_t tracked = 0;
    for (const Node& n : scene.nodes) {
        tracked += n.track ? 1 : 0;
    }
    std::printf("tracked objects: %zu\n", tracked);
    const LightCounts lights = countLights(scene);
    std::printf("lights: %zu%s\n", scene.lights.size(),
                scene.lights.empty() ? " (the built-in sun lights the scene)" : "");
    if (!scene.lights.empty()) {
        std::printf("  %d directional, %d point, %d spot%s\n", lights.directional, lights.point,
                    lights.spot,
                    lights.unplaced > 0
                        ? (", " + std::to_string(lights.unplaced) + " on no node (off)").c_str()
                        : "");
    }
    // Every caster by name; lights that cast none, by name while few, else counted by reason.
    const std::vector<ShadowChoice> choices =
        chooseShadowCasters(scene, settings.options().shadows).lights;
    const std::size_t quiet = std::size_t(
        std::count_if(choices.begin(), choices.end(), [](const auto& c) { return !c.casts; }));
    std::vector<std::pair<std::string, int>> reasons;
    for (const ShadowChoice& c : choices) {
        if (c.casts || quiet <= 16) {
            std::printf("  %-16s %s shadows: %s\n", c.name.c_str(), c.casts ? "casts" : "no",
                        c.why.c_str());
            continue;
        }
        auto it = std::find_if(reasons.begin(), reasons.end(),
                               [&](const auto& r) { return r.first == c.why; });
        if (it == reasons.end()) {
            reasons.push_back({c.why, 0});
            it = reasons.end() - 1;
        }
        ++it->second;
    }
    for (const auto& [why, count] : reasons) {
        std::printf("  %d lights      no shadows: %s\n", count, why.c_str());
    }
    const int threshold = settings.options().lights.clusterThreshold;
    std::printf("light culling: %s (%d point/spot light%s, lights.clusterThreshold=%d)\n",
                lights.culled() >= threshold ? "yes, clustered" : "no, every pixel loops over all",
                lights.culled(), lights.culled() == 1 ? "" : "s", threshold);
    std::printf("animations: %zu (%.2f s)%s\n", scene.animations.size(),
                double(scene.animationDuration()),
                scene.animations.empty()                 ? ""
                : settings.options().scene.animation < 0 ? ", all play"
                                                         : ", one plays");
    for (std::size_t i = 0; i < scene.animations.size(); ++i) {
        const Animation& a = scene.animations[i];
        int chosen = settings.options().scene.animation;
        std::printf("  %zu %-16s %.2f s, %zu channels%s\n", i,
                    a.name.empty() ? "(unnamed)" : a.name.c_str(), double(a.duration),
                    a.channels.size(), chosen < 0 || chosen == int(i) ? ", plays" : "");
    }
    if (!scene.variants.empty()) {
        std::printf("variants: %zu (KHR_materials_variants; showing %s)\n", scene.variants.size(),
                    scene.variant < 0 ? "the default materials"
                                      : ("variant " + std::to_string(scene.variant)).c_str());
        for (std::size_t i = 0; i < scene.variants.size(); ++i) {
            std::printf("  %zu %s\n", i, scene.variants[i].c_str());
        }
    }
    printSkinsAndMorphs(scene);
    if (playback) {
        const PathEvaluator& e = playback->evaluator();
        std::printf("path: %s (%s, %zu keys, %zu events, %.2f s at speed %g)\n",
                    cl.value("path").c_str(), e.loop() ? "loop" : "open",
                    playback->path().keys.size(), playback->path().events.size(),
                    (e.end() - e.start()) / playback->speed(), playback->speed());
        std::printf("frames: %d at %d fps (render --range splits them)\n",
                    playback->frameCount(fps), fps);
    }
    if (environment) {
        std::printf("environment: %s, %dx%d\n", environment->name.c_str(), environment->width,
                    environment->height);
    }
    PlanView view;
    view.trackedObjects = tracked;
    view.environmentFile = environment;
    FramePlan plan = planFrame(scene, settings.options(), view);
    std::printf("passes:\n");
    for (const PassDecision& d : plan.decisions) {
        std::printf("  %-3s %-17s %s\n", d.runs ? "yes" : "no", d.pass.c_str(), d.why.c_str());
    }
    return kExitOk;
}

} // namespace cliphud
