#include "app/gui/viewer_panel.h"

#include "app/gui/scene_choice_panel.h"
#include "app/gui/settings_panel.h"

#include "app/gui/tracked_objects_panel.h"
#include "app/viewer/hotkeys.h"

#include <imgui.h>

#include <algorithm>
#include <numeric>

namespace cliphud {

void PanelState::pushFrameTime(float ms) {
    frameMs[std::size_t(frameMsHead)] = ms;
    frameMsHead = (frameMsHead + 1) % int(frameMs.size());
}

void drawViewerPanel(PanelState& s, const Scene& scene, Settings& settings,
                     const FrameStats& stats) {
    s.panelLeft = s.panelRight = 0.0f;
    if (!s.showPanel) {
        return;
    }
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("cliphud", &s.showPanel);
    if (!ImGui::IsWindowCollapsed()) {
        s.panelLeft = ImGui::GetWindowPos().x;
        s.panelRight = s.panelLeft + ImGui::GetWindowSize().x;
    }
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::TextWrapped("%s", s.sceneName.c_str());
        ImGui::Text("%zu nodes, %zu meshes, %zu triangles", s.nodes, s.meshes, s.triangles);
        int picked = drawSceneChoices(scene, settings);
        if (picked >= 0) {
            s.openScene = picked;
        }
        ImGui::TextDisabled("drop a .gltf/.glb on the window to open it");
    }
    if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        // The viewer's own camera, moved by the mode in the Path section (orbit, fly, path), or
        // one of the scene's cameras.
        const char* current = s.sceneCamera < 0
                                  ? "free camera"
                                  : scene.cameras[std::size_t(s.sceneCamera)].name.c_str();
        if (ImGui::BeginCombo("view", current)) {
            if (ImGui::Selectable("free camera", s.sceneCamera < 0)) {
                s.sceneCamera = -1;
            }
            for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
                const std::string& name = scene.cameras[i].name;
                std::string label = (name.empty() ? "camera" : name) + "##" + std::to_string(i);
                if (scene.cameras[i].node >= 0 &&
                    ImGui::Selectable(label.c_str(), s.sceneCamera == int(i))) {
                    s.sceneCamera = int(i);
                }
            }
            ImGui::EndCombo();
        }
        ImGui::SliderFloat("fov", &s.fovDegrees, 10.0f, 120.0f, "%.0f deg");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("Vertical field of view of the free camera (orbit, fly, path)");
        }
        if (ImGui::Button(withKey("reset camera", Hotkey::ResetCamera).c_str())) {
            s.resetCamera = true;
        }
    }
    if (ImGui::CollapsingHeader("Render", ImGuiTreeNodeFlags_DefaultOpen)) {
        drawSettingsSection(settings, "render");
        ImGui::Checkbox(withKey("vsync", Hotkey::ToggleVsync).c_str(), &s.vsync);
        if (ImGui::Button(withKey("screenshot", Hotkey::Screenshot).c_str())) {
            s.screenshotRequested = true;
        }
    }
    if (ImGui::CollapsingHeader("SSR")) {
        drawSettingsSection(settings, "ssr");
    }
    if (ImGui::CollapsingHeader("Overlay")) {
        drawSettingsSection(settings, "overlay");
        if (s.tracked) {
            static const std::vector<PlacedMarker> kNone;
            drawTrackedObjectsList(*s.tracked, s.markers ? *s.markers : kNone);
        }
    }
    if (ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) {
        float sum = std::accumulate(s.frameMs.begin(), s.frameMs.end(), 0.0f);
        int filled = int(
            std::count_if(s.frameMs.begin(), s.frameMs.end(), [](float v) { return v > 0.0f; }));
        float mean = filled > 0 ? sum / float(filled) : 0.0f;
        ImGui::Text("frame %.2f ms (%.0f fps), CPU clock", mean, mean > 0 ? 1000.0f / mean : 0.0f);
        ImGui::PlotLines("##frametimes", s.frameMs.data(), int(s.frameMs.size()), s.frameMsHead,
                         nullptr, 0.0f, std::max(33.0f, mean * 2.0f), ImVec2(0, 50));
        drawSettingsSection(settings, "stats");
        if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingStretchProp)) {
            for (const PassRecord& p : stats.passes) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                if (p.culled) {
                    ImGui::TextDisabled("%s", p.name.c_str());
                } else {
                    ImGui::TextUnformatted(p.name.c_str());
                }
                if (ImGui::IsItemHovered()) {
                    ImGui::SetTooltip("%s", p.reason.c_str());
                }
                ImGui::TableNextColumn();
                if (p.milliseconds >= 0.0) {
                    ImGui::Text("%.2f ms", p.milliseconds);
                } else {
                    ImGui::TextDisabled(p.culled ? "culled" : "-");
                }
            }
            ImGui::EndTable();
        }
        ImGui::Text("targets %.1f MiB, textures %.1f MiB", double(stats.poolBytes) / 1048576.0,
                    double(stats.textureBytes) / 1048576.0);
        ImGui::Text("draws %d visible, %d culled; %.2f M triangles", stats.drawsVisible,
                    stats.drawsCulled, double(stats.trianglesDrawn) / 1e6);
        if (stats.lodObjects > 0) {
            ImGui::Text("levels of detail: %ld of %ld coarser, %ld hidden", stats.lodCoarser,
                        stats.lodObjects, stats.lodHidden);
        }
        if (stats.instanceBytes > 0) {
            ImGui::Text("instances %ld drawn", stats.instancesDrawn);
        }
        if (!stats.clock.empty()) {
            ImGui::TextDisabled("pass clock: %s", stats.clock.c_str());
        }
        ImGui::TextWrapped("%s", s.contextDescription.c_str());
    }
    if (!s.statusLine.empty()) {
        ImGui::Separator();
        if (s.statusIsError) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
            ImGui::TextWrapped("%s", s.statusLine.c_str());
            ImGui::PopStyleColor();
        } else {
            ImGui::TextWrapped("%s", s.statusLine.c_str());
        }
    }
    ImGui::TextDisabled("%s: help", keyName(hotkeyRow(Hotkey::ToggleHelp).key).c_str());
    ImGui::End();
}

void drawHelpOverlay(PanelState& s) {
    if (!s.showHelp) {
        return;
    }
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("Hotkeys", &s.showHelp,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextUnformatted(hotkeysHelpText().c_str());
    ImGui::End();
}

} // namespace cliphud
