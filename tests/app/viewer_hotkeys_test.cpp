// The viewer's hotkeys end to end under Xvfb: xdotool taps F1, F2 and F3 at the running window
// (press and release with no time between, shorter than any frame), and the last frame must
// equal a run that starts with SSR and the HUD off and gets only F1. A third run with only F1
// shows that SSR and the HUD change the picture, so the match is not trivially true. The
// scene clock advances by a fixed step, so frame N is the same picture however fast it came.

#include "app/io/png_file.h"
#include "tests/support/image_compare.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

// Runs the viewer for 40 frames and taps `keys` once its window is mapped; the window gets
// the keyboard focus first (there is no window manager to give it).
Image viewWithKeys(const std::string& dir, const std::string& name, const std::string& keys,
                   const std::string& options = "") {
    std::string shot = dir + "/" + name + ".png";
    std::string script = shellQuote(CLIPHUD_EXE) + " view --size 640x360 --frames 40 --step 0.05 " +
                         options + " --screenshot " + shot + " & pid=$!; " +
                         "xdotool search --sync --onlyvisible --name '^cliphud$' windowfocus "
                         "--sync key --delay 0 " +
                         keys + "; wait $pid";
    CommandResult r =
        runShell("xvfb-run -a -s '-screen 0 1280x720x24' sh -c \"" + script + "\" 2>&1");
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    return readPng(shot);
}

TEST(ViewerHotkeys, TapsShorterThanAFrameAreNeverLost) {
    ASSERT_EQ(runShell("command -v xvfb-run").exitCode, 0)
        << "xvfb-run is missing: install xvfb and xauth (the README's test command does)";
    if (runShell("command -v xdotool").exitCode != 0) {
        GTEST_SKIP() << "xdotool is missing (./dev.sh installs it): no synthetic key taps";
    }
    std::string dir = freshDir("viewer_hotkeys");
    Image tapped = viewWithKeys(dir, "tapped", "F1 F2 F3");
    Image reference =
        viewWithKeys(dir, "reference", "F1", "--set ssr.enabled=false --set overlay.enabled=false");
    Image untouched = viewWithKeys(dir, "untouched", "F1");

    ImageDifference same = compareImages(reference, tapped);
    ASSERT_TRUE(same.sameSize);
    EXPECT_LT(same.fractionOver, 0.001) << "F2 or F3 was lost: " << dir;
    ImageDifference changed = compareImages(reference, untouched);
    EXPECT_GT(changed.fractionOver, 0.01) << "SSR and the HUD should show: " << dir;
    // F1 hid the panel: the sky at its title bar is bright in every run.
    const std::uint8_t* titleBar = tapped.at(40, 15);
    EXPECT_GT(int(titleBar[0]) + titleBar[1] + titleBar[2], 3 * 120) << dir;
}

} // namespace
} // namespace cliphud::test
