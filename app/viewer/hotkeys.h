#pragma once
// The viewer's one-shot keys as one table of {key, label, action}. The same rows run the
// actions, write the help (`cliphud view --help` and the H overlay) and name the keys in panel
// labels, so a key changes in one place. Actions run on key events (KeyEventQueue), one per
// press: a tap shorter than a frame still counts, two taps in one frame count twice (a toggle
// ends where it started, as at any frame rate), and a held key's repeats run nothing (holding F2
// must not flicker SSR). Held keys (fly movement) and the mouse stay state-based in
// CameraControls; they are only listed here, for the help.

#include "app/gui/viewer_panel.h"
#include "app/viewer/camera_controls.h"
#include "app/viewer/key_event_queue.h"
#include "render/camera.h"
#include "render/settings.h"

#include <string>
#include <vector>

namespace cliphud {

// What the actions may change.
struct HotkeyContext {
    PanelState& panel;
    Settings& settings;
    CameraControls& controls;
    const Camera& current; // the camera shown last frame: where C starts flying, what K records
    bool& paused;          // the scene clock
    bool quit = false;     // set by Esc; the loop closes the window
};

// Names a row for the panel labels that show its key.
enum class Hotkey {
    TogglePanel,
    ToggleHelp,
    ResetCamera,
    ToggleVsync,
    PauseClock,
    ToggleSsr,
    ToggleOverlay,
    CycleMsaa,
    Screenshot,
    Quit,
    CameraMode,
    PathPlayPause,
    PathAddKey,
};

struct HotkeyRow {
    Hotkey id;
    int key;           // GLFW_KEY_*
    const char* label; // its line in the help
    void (*action)(HotkeyContext&);
};

// Every row, in help order.
const std::vector<HotkeyRow>& hotkeyTable();
const HotkeyRow& hotkeyRow(Hotkey id);

// The keys the fly camera reads as state each frame.
struct FlyKeys {
    int forward, back, left, right, down, up; // GLFW_KEY_*
};
const FlyKeys& flyKeys();

// "F2", "Esc", "Space", "K": how the help and the panel write a GLFW key; "?" for one the
// viewer does not use.
std::string keyName(int glfwKey);
// `text` followed by the row's key, "reset camera (R)", for a panel label.
std::string withKey(const std::string& text, Hotkey id);

// Mouse, held keys, then every row: two columns, one line each.
const std::string& hotkeysHelpText();

// Runs the action of every press in `events`, oldest first; releases and repeats run nothing.
// While ImGui wants the keyboard (a text field is active) the events are dropped rather than
// kept: what was typed into the field must never toggle anything later. Returns how many
// actions ran.
int dispatchHotkeys(const std::vector<KeyEvent>& events, bool imguiWantsKeyboard,
                    HotkeyContext& context);

} // namespace cliphud
