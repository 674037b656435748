#include "app/gui/path_panel.h"

#include "app/io/path_file.h"
#include "app/viewer/hotkeys.h"

#include <imgui.h>

#include <cstdio>
#include <cstring>

namespace cliphud {

void drawPathPanel(PathPanelState& s, CameraControls& controls, const Scene& scene,
                   Settings& settings, const Camera& current) {
    // Same title as the panel: ImGui appends this section to that window.
    ImGui::Begin("cliphud");
    if (!ImGui::CollapsingHeader("Path", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::End();
        return;
    }
    PathSession& session = controls.path();
    int mode = int(controls.mode());
    ImGui::TextUnformatted(withKey("camera", Hotkey::CameraMode).c_str());
    for (CameraMode m : {CameraMode::Orbit, CameraMode::Fly, CameraMode::Path}) {
        ImGui::SameLine();
        if (ImGui::RadioButton(cameraModeName(m), mode == int(m))) {
            controls.setMode(m, current, settings);
        }
    }
    if (controls.mode() == CameraMode::Fly) {
        float speed = controls.fly().speed();
        if (ImGui::SliderFloat("fly speed", &speed, 0.5f, 200.0f, "%.1f m/s",
                               ImGuiSliderFlags_Logarithmic)) {
            controls.fly().setSpeed(speed);
        }
    }

    PathPlayback* play = session.playback();
    if (play) {
        const PathEvaluator& e = play->evaluator();
        float t = float(play->time());
        ImGui::SetNextItemWidth(-60.0f);
        if (ImGui::SliderFloat("##time", &t, float(e.start()), float(e.end()), "%.2f s")) {
            play->seek(double(t));
            controls.setMode(CameraMode::Path, current, settings);
        }
        ImGui::SameLine();
        if (ImGui::Button(play->playing() ? "pause" : "play", ImVec2(50, 0))) {
            play->setPlaying(!play->playing());
            controls.setMode(CameraMode::Path, current, settings);
        }
        float speed = float(play->speed());
        if (ImGui::SliderFloat("speed", &speed, 0.1f, 4.0f, "%.2fx")) {
            play->setSpeed(double(speed));
        }
        bool loop = session.path().loop;
        if (ImGui::Checkbox("loop", &loop)) {
            session.setLoop(loop, settings);
        }
    } else {
        ImGui::TextDisabled("%s",
                            withKey("no path: load one, or add keys", Hotkey::PathAddKey).c_str());
    }

    if (ImGui::Button(withKey("add key from camera", Hotkey::PathAddKey).c_str())) {
        session.addKey(current, settings);
    }
    const CameraPath& path = session.path();
    if (!path.keys.empty() && ImGui::BeginTable("keys", 3, ImGuiTableFlags_SizingStretchProp)) {
        for (std::size_t i = 0; i < path.keys.size(); ++i) {
            ImGui::PushID(int(i));
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            double t = path.keys[i].t;
            ImGui::SetNextItemWidth(90.0f);
            ImGui::InputDouble("##t", &t, 0.0, 0.0, "%.2f s");
            if (ImGui::IsItemDeactivatedAfterEdit()) {
                session.setKeyTime(i, t, settings);
            }
            ImGui::TableNextColumn();
            const glm::dvec3& eye = path.keys[i].eye;
            ImGui::Text("%.1f %.1f %.1f", eye.x, eye.y, eye.z);
            ImGui::TableNextColumn();
            if (ImGui::SmallButton("go") && session.playback()) {
                session.playback()->seek(path.keys[i].t);
                session.playback()->setPlaying(false);
                controls.setMode(CameraMode::Path, current, settings);
            }
            ImGui::SameLine();
            bool removed = ImGui::SmallButton("x");
            ImGui::PopID();
            if (removed) {
                session.removeKey(i, settings);
                break; // the table changed under us
            }
        }
        ImGui::EndTable();
    }
    for (const PathEvent& ev : path.events) {
        std::string text;
        for (const auto& [key, value] : ev.set) {
            text += " " + key + "=" + value;
        }
        ImGui::TextDisabled("at %.2f s:%s", ev.t, text.c_str());
    }

    ImGui::SetNextItemWidth(-110.0f);
    ImGui::InputText("##file", s.file, sizeof s.file);
    ImGui::SameLine();
    if (ImGui::Button("save")) {
        try {
            savePathFile(s.file, path);
            session.setFile(s.file);
            s.status = std::string("saved ") + s.file;
            s.statusIsError = false;
        } catch (const std::exception& e) {
            s.status = e.what();
            s.statusIsError = true;
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("load")) {
        try {
            session.set(resolvePath(s.file, scene), s.file, settings);
            controls.setMode(CameraMode::Path, current, settings);
            s.status = std::string("loaded ") + s.file;
            s.statusIsError = false;
        } catch (const std::exception& e) {
            s.status = e.what(); // the current path stays
            s.statusIsError = true;
        }
    }
    if (!s.status.empty()) {
        ImGui::TextColored(s.statusIsError ? ImVec4(1.0f, 0.4f, 0.4f, 1.0f)
                                           : ImVec4(0.7f, 0.7f, 0.7f, 1.0f),
                           "%s", s.status.c_str());
    }
    ImGui::TextDisabled("file: a path .json, 'default' or 'scene[:N]'");
    ImGui::End();
}

} // namespace cliphud
