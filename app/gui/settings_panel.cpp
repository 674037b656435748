#include "app/gui/settings_panel.h"

#include <imgui.h>

#include <string>

namespace cliphud {
namespace {

// A combo over the row's accepted words; true when the user picked another.
bool choiceCombo(Settings& settings, const SettingSpec& spec, const std::string& label) {
    bool changed = false;
    std::string current = settings.text(spec.key);
    if (ImGui::BeginCombo(label.c_str(), current.c_str())) {
        for (const std::string& c : spec.choices) {
            if (ImGui::Selectable(c.c_str(), c == current)) {
                settings.set(spec.key, c);
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

} // namespace

bool drawSettingsSection(Settings& settings, const std::string& prefix) {
    bool changed = false;
    for (const SettingSpec& spec : settingSpecs()) {
        // Comparison variants stay reachable from --set and `cliphud bench`, not offered here.
        if (spec.key.compare(0, prefix.size() + 1, prefix + ".") != 0 || spec.comparisonOnly) {
            continue;
        }
        const std::string label = spec.key.substr(prefix.size() + 1) + "##" + spec.key;
        double value = settings.number(spec.key);
        switch (spec.type) {
        case SettingType::Bool: {
            bool b = value != 0.0;
            if (ImGui::Checkbox(label.c_str(), &b)) {
                settings.setNumber(spec.key, b ? 1.0 : 0.0);
                changed = true;
            }
            break;
        }
        case SettingType::Int:
            if (!spec.choices.empty()) {
                changed = choiceCombo(settings, spec, label) || changed;
            } else {
                int i = int(value);
                if (ImGui::SliderInt(label.c_str(), &i, int(spec.minimum), int(spec.maximum))) {
                    settings.setNumber(spec.key, i);
                    changed = true;
                }
            }
            break;
        case SettingType::Float: {
            float f = float(value);
            bool wide = spec.maximum / std::max(spec.minimum, 1e-6) > 100.0 && spec.minimum > 0.0;
            if (ImGui::SliderFloat(label.c_str(), &f, float(spec.minimum), float(spec.maximum),
                                   "%.3g", wide ? ImGuiSliderFlags_Logarithmic : 0)) {
                settings.setNumber(spec.key, f);
                changed = true;
            }
            break;
        }
        case SettingType::Choice:
            changed = choiceCombo(settings, spec, label) || changed;
            break;
        }
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("%s\n%s", spec.key.c_str(), spec.help.c_str());
        }
    }
    return changed;
}

} // namespace cliphud
