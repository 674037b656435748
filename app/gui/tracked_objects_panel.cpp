#include "app/gui/tracked_objects_panel.h"

#include <imgui.h>

#include <cstdio>

namespace cliphud {

void drawTrackedObjectsList(const std::vector<TrackedObject>& objects,
                            const std::vector<PlacedMarker>& markers) {
    ImGui::Text("%zu tracked object%s", objects.size(), objects.size() == 1 ? "" : "s");
    if (objects.empty()) {
        return;
    }
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                  ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
    const float height = ImGui::GetTextLineHeightWithSpacing() *
                         float(std::min<std::size_t>(objects.size() + 1, 12));
    if (!ImGui::BeginTable("tracked", 4, flags, ImVec2(0.0f, height))) {
        return;
    }
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("object");
    ImGui::TableSetupColumn("kind");
    ImGui::TableSetupColumn("state");
    ImGui::TableSetupColumn("m", ImGuiTableColumnFlags_WidthFixed, 50.0f);
    ImGui::TableHeadersRow();
    ImGuiListClipper clipper;
    clipper.Begin(int(objects.size()));
    while (clipper.Step()) {
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const TrackedObject& o = objects[std::size_t(i)];
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextColored(ImVec4(o.colour.r, o.colour.g, o.colour.b, 1.0f), "%s",
                               o.label.empty() ? o.id.c_str() : o.label.c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(o.kind.c_str());
            ImGui::TableNextColumn();
            if (std::size_t(i) < markers.size()) {
                const PlacedMarker& m = markers[std::size_t(i)];
                const char* state = !m.valid ? "invalid" : markerStateName(m.state);
                if (m.valid && !m.visible) {
                    ImGui::TextDisabled("%s (%s)", state, m.crowded ? "crowded" : "hidden");
                } else if (m.edge != BorderEdge::None) {
                    ImGui::Text("%s, %s edge", state, borderEdgeName(m.edge));
                } else {
                    ImGui::TextUnformatted(state);
                }
                ImGui::TableNextColumn();
                ImGui::Text("%.0f", double(m.distance));
            } else {
                ImGui::TableNextColumn();
            }
        }
    }
    ImGui::EndTable();
}

} // namespace cliphud
