#include "app/viewer/hotkeys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <stdexcept>

namespace cliphud {
namespace {

// Lines of the help that are not rows: the mouse and the held keys.
struct HelpLine {
    std::string input;
    std::string text;
};

std::vector<HelpLine> stateLines() {
    const FlyKeys& f = flyKeys();
    return {
        {"left drag", "orbit the camera (fly: look around)"},
        {"right drag", "pan"},
        {"wheel", "zoom"},
        {keyName(f.forward) + " " + keyName(f.left) + " " + keyName(f.back) + " " +
             keyName(f.right),
         "fly: forward, left, back, right"},
        {keyName(f.down) + " " + keyName(f.up), "fly: down, up (Shift: 4x faster)"},
        {"drop a file", "open a .gltf or .glb scene"},
    };
}

void appendLine(std::string& out, const std::string& input, const std::string& text) {
    char column[32];
    std::snprintf(column, sizeof column, "  %-14s", input.c_str());
    out += column;
    out += text;
    out += '\n';
}

} // namespace

const std::vector<HotkeyRow>& hotkeyTable() {
    static const std::vector<HotkeyRow> table = {
        {Hotkey::TogglePanel, GLFW_KEY_F1, "show or hide the panel",
         [](HotkeyContext& c) { c.panel.showPanel = !c.panel.showPanel; }},
        {Hotkey::ToggleHelp, GLFW_KEY_H, "show or hide this help",
         [](HotkeyContext& c) { c.panel.showHelp = !c.panel.showHelp; }},
        {Hotkey::ResetCamera, GLFW_KEY_R, "reset the camera",
         [](HotkeyContext& c) { c.panel.resetCamera = true; }},
        {Hotkey::ToggleVsync, GLFW_KEY_V, "toggle vsync",
         [](HotkeyContext& c) { c.panel.vsync = !c.panel.vsync; }},
        {Hotkey::PauseClock, GLFW_KEY_SPACE, "pause or play the scene clock (animations)",
         [](HotkeyContext& c) { c.paused = !c.paused; }},
        {Hotkey::ToggleSsr, GLFW_KEY_F2, "toggle screen-space reflections (ssr.enabled)",
         [](HotkeyContext& c) {
             c.settings.change([](Options& o) { o.ssr.enabled = !o.ssr.enabled; });
         }},
        {Hotkey::ToggleOverlay, GLFW_KEY_F3, "toggle the HUD overlay (overlay.enabled)",
         [](HotkeyContext& c) {
             c.settings.change([](Options& o) { o.overlay.enabled = !o.overlay.enabled; });
         }},
        {Hotkey::CycleMsaa, GLFW_KEY_F4, "cycle MSAA: off, 2x, 4x, 8x (render.msaa)",
         [](HotkeyContext& c) {
             c.settings.change(
                 [](Options& o) { o.render.msaa = o.render.msaa * 2 > 8 ? 1 : o.render.msaa * 2; });
         }},
        {Hotkey::Screenshot, GLFW_KEY_F12,
         "save a screenshot (cliphud_NNN.png in the current folder)",
         [](HotkeyContext& c) { c.panel.screenshotRequested = true; }},
        {Hotkey::Quit, GLFW_KEY_ESCAPE, "quit", [](HotkeyContext& c) { c.quit = true; }},
        {Hotkey::CameraMode, GLFW_KEY_C, "camera mode: orbit, fly, path playback",
         [](HotkeyContext& c) {
             CameraMode next = CameraMode((int(c.controls.mode()) + 1) % 3);
             c.controls.setMode(next, c.current, c.settings);
         }},
        {Hotkey::PathPlayPause, GLFW_KEY_P, "path: play or pause",
         [](HotkeyContext& c) {
             if (PathPlayback* play = c.controls.path().playback()) {
                 play->setPlaying(!play->playing());
             }
         }},
        {Hotkey::PathAddKey, GLFW_KEY_K, "path: add a key from the current camera (record)",
         [](HotkeyContext& c) { c.controls.path().addKey(c.current, c.settings); }},
    };
    return table;
}

const HotkeyRow& hotkeyRow(Hotkey id) {
    for (const HotkeyRow& row : hotkeyTable()) {
        if (row.id == id) {
            return row;
        }
    }
    throw std::logic_error("hotkey without a row in the table");
}

const FlyKeys& flyKeys() {
    static const FlyKeys keys{GLFW_KEY_W, GLFW_KEY_S, GLFW_KEY_A,
                              GLFW_KEY_D, GLFW_KEY_Q, GLFW_KEY_E};
    return keys;
}

std::string keyName(int key) {
    if ((key >= GLFW_KEY_A && key <= GLFW_KEY_Z) || (key >= GLFW_KEY_0 && key <= GLFW_KEY_9)) {
        return std::string(1, char(key)); // GLFW's codes for these are their ASCII capitals
    }
    if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F25) {
        return "F" + std::to_string(key - GLFW_KEY_F1 + 1);
    }
    switch (key) {
    case GLFW_KEY_SPACE:
        return "Space";
    case GLFW_KEY_ESCAPE:
        return "Esc";
    default:
        return "?";
    }
}

std::string withKey(const std::string& text, Hotkey id) {
    return text + " (" + keyName(hotkeyRow(id).key) + ")";
}

const std::string& hotkeysHelpText() {
    static const std::string text = [] {
        std::string out;
        for (const HelpLine& line : stateLines()) {
            appendLine(out, line.input, line.text);
        }
        for (const HotkeyRow& row : hotkeyTable()) {
            appendLine(out, keyName(row.key), row.label);
        }
        return out;
    }();
    return text;
}

int dispatchHotkeys(const std::vector<KeyEvent>& events, bool imguiWantsKeyboard,
                    HotkeyContext& context) {
    if (imguiWantsKeyboard) {
        return 0;
    }
    int ran = 0;
    for (const KeyEvent& event : events) {
        if (event.action != GLFW_PRESS) {
            continue;
        }
        for (const HotkeyRow& row : hotkeyTable()) {
            if (row.key == event.key) {
                row.action(context);
                ++ran;
                break;
            }
        }
    }
    return ran;
}

} // namespace cliphud
