// The hotkey table without a window: synthetic GLFW key events through the queue and the
// dispatcher, the semantics of taps inside one frame, ImGui's keyboard capture, and the table
// itself (unique keys, labels, the help listing every row).

#include "app/viewer/hotkeys.h"
#include "app/viewer/key_event_queue.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <set>

namespace cliphud::test {
namespace {

// What one viewer frame's actions touch.
struct Viewer {
    PanelState panel;
    Settings settings;
    CameraControls controls;
    Camera shown;
    bool paused = false;
    KeyEventQueue queue;

    void tap(int key) {
        queue.push({key, GLFW_PRESS});
        queue.push({key, GLFW_RELEASE});
    }
    // One frame's drain, as the view command does it; returns the actions run.
    int frame(bool imguiWantsKeyboard = false) {
        HotkeyContext context{panel, settings, controls, shown, paused};
        int ran = dispatchHotkeys(queue.drain(), imguiWantsKeyboard, context);
        quit = quit || context.quit;
        return ran;
    }
    bool quit = false;
};

TEST(Hotkeys, ATapInsideOneFrameRunsItsActionOnce) {
    Viewer v;
    ASSERT_EQ(v.settings.number("ssr.enabled"), 1.0);
    v.tap(GLFW_KEY_F2); // press and release before the frame: io.KeysDown never saw it down
    EXPECT_EQ(v.frame(), 1);
    EXPECT_EQ(v.settings.number("ssr.enabled"), 0.0);
    EXPECT_EQ(v.frame(), 0); // drained: the next frame does not run it again
    EXPECT_EQ(v.settings.number("ssr.enabled"), 0.0);
}

TEST(Hotkeys, TwoTapsInOneFrameRunTwiceLikeTwoTapsInTwoFrames) {
    Viewer v;
    v.tap(GLFW_KEY_F3);
    v.tap(GLFW_KEY_F3);
    v.tap(GLFW_KEY_F1);
    EXPECT_EQ(v.frame(), 3);
    EXPECT_EQ(v.settings.number("overlay.enabled"), 1.0); // off and on again
    EXPECT_FALSE(v.panel.showPanel);

    Viewer w;
    w.tap(GLFW_KEY_F3);
    w.frame();
    w.tap(GLFW_KEY_F3);
    w.frame();
    EXPECT_EQ(w.settings.number("overlay.enabled"), v.settings.number("overlay.enabled"));
}

TEST(Hotkeys, AHeldKeyRunsOnceHowEverLongItRepeats) {
    Viewer v;
    v.queue.push({GLFW_KEY_F2, GLFW_PRESS});
    v.queue.push({GLFW_KEY_F2, GLFW_REPEAT});
    EXPECT_EQ(v.frame(), 1);
    v.queue.push({GLFW_KEY_F2, GLFW_REPEAT});
    v.queue.push({GLFW_KEY_F2, GLFW_REPEAT});
    EXPECT_EQ(v.frame(), 0);
    v.queue.push({GLFW_KEY_F2, GLFW_RELEASE});
    EXPECT_EQ(v.frame(), 0);
    EXPECT_EQ(v.settings.number("ssr.enabled"), 0.0);
}

TEST(Hotkeys, KeysTypedWhileImGuiHasTheKeyboardAreDroppedNotDeferred) {
    Viewer v;
    v.tap(GLFW_KEY_F2);
    v.tap(GLFW_KEY_K);
    v.tap(GLFW_KEY_ESCAPE);
    EXPECT_EQ(v.frame(true), 0);
    EXPECT_EQ(v.frame(false), 0); // the text field let go: what it got stays its own
    EXPECT_EQ(v.settings.number("ssr.enabled"), 1.0);
    EXPECT_TRUE(v.controls.path().empty());
    EXPECT_FALSE(v.quit);
}

TEST(Hotkeys, UnknownKeysAndModifiersAreHarmless) {
    Viewer v;
    v.tap(GLFW_KEY_UNKNOWN);
    v.tap(GLFW_KEY_LEFT_SHIFT);
    v.tap(GLFW_KEY_W); // a fly key: held state, not a row
    EXPECT_EQ(v.frame(), 0);
}

TEST(Hotkeys, EveryRowDoesWhatItsLabelSays) {
    Viewer v;
    v.tap(GLFW_KEY_H);
    v.tap(GLFW_KEY_R);
    v.tap(GLFW_KEY_V);
    v.tap(GLFW_KEY_SPACE);
    v.tap(GLFW_KEY_F12);
    v.tap(GLFW_KEY_K);
    EXPECT_EQ(v.frame(), 6);
    EXPECT_TRUE(v.panel.showHelp);
    EXPECT_TRUE(v.panel.resetCamera);
    EXPECT_FALSE(v.panel.vsync);
    EXPECT_TRUE(v.paused);
    EXPECT_TRUE(v.panel.screenshotRequested);
    EXPECT_EQ(v.controls.path().path().keys.size(), 1u);
    EXPECT_FALSE(v.quit);

    for (double samples : {2.0, 4.0, 8.0, 1.0}) {
        v.tap(GLFW_KEY_F4);
        v.frame();
        EXPECT_EQ(v.settings.number("render.msaa"), samples);
    }
    for (CameraMode mode : {CameraMode::Fly, CameraMode::Path, CameraMode::Orbit}) {
        v.tap(GLFW_KEY_C);
        v.frame();
        EXPECT_EQ(v.controls.mode(), mode);
    }
    PathPlayback* play = v.controls.path().playback(); // the path of one key recorded above
    ASSERT_NE(play, nullptr);
    bool playing = play->playing();
    v.tap(GLFW_KEY_P);
    v.frame();
    EXPECT_NE(play->playing(), playing);
    v.tap(GLFW_KEY_ESCAPE);
    v.frame();
    EXPECT_TRUE(v.quit);
}

TEST(Hotkeys, TableHasOneRowPerIdWithUniqueNamedKeysAndLabels) {
    std::set<int> keys;
    std::set<Hotkey> ids;
    const FlyKeys& fly = flyKeys();
    std::set<int> held = {fly.forward, fly.back, fly.left, fly.right, fly.down, fly.up};
    for (const HotkeyRow& row : hotkeyTable()) {
        EXPECT_TRUE(keys.insert(row.key).second) << keyName(row.key) << " is in two rows";
        EXPECT_TRUE(ids.insert(row.id).second) << row.label;
        EXPECT_NE(row.label, nullptr);
        EXPECT_GT(std::string(row.label).size(), 0u);
        EXPECT_NE(row.action, nullptr) << row.label;
        EXPECT_NE(keyName(row.key), "?") << row.label;
        EXPECT_EQ(held.count(row.key), 0u) << keyName(row.key) << " is also a fly key";
        EXPECT_EQ(&hotkeyRow(row.id), &row);
    }
    EXPECT_EQ(ids.size(), std::size_t(Hotkey::PathAddKey) + 1); // every id has its row
    EXPECT_EQ(held.size(), 6u);
}

TEST(Hotkeys, HelpListsEveryRowAndTheHeldKeys) {
    const std::string& help = hotkeysHelpText();
    for (const HotkeyRow& row : hotkeyTable()) {
        std::string name = keyName(row.key);
        std::string line = "  " + name + std::string(14 - name.size(), ' ') + row.label + "\n";
        EXPECT_NE(help.find(line), std::string::npos) << line;
    }
    EXPECT_NE(help.find("  W A S D       fly: forward, left, back, right\n"), std::string::npos);
    EXPECT_NE(help.find("  Q E           fly: down, up"), std::string::npos);
    EXPECT_NE(help.find("left drag"), std::string::npos);
}

TEST(Hotkeys, PanelLabelsNameTheRowsKey) {
    EXPECT_EQ(withKey("reset camera", Hotkey::ResetCamera), "reset camera (R)");
    EXPECT_EQ(withKey("screenshot", Hotkey::Screenshot), "screenshot (F12)");
    EXPECT_EQ(keyName(GLFW_KEY_ESCAPE), "Esc");
    EXPECT_EQ(keyName(GLFW_KEY_SPACE), "Space");
    EXPECT_EQ(keyName(GLFW_KEY_F2), "F2");
}

} // namespace
} // namespace cliphud::test
