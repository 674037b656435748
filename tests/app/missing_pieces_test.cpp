// What a machine or a user's files can lack, one by one, as a user meets them: no libEGL, no GL
// driver behind it, no display for the viewer, files that are missing or cannot be read, and a disk
// that fills up while frames are written. Each must end with one clear line and a non-zero exit,
// and leave no partial file that looks complete.

#include "app/io/png_file.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

namespace cliphud::test {
namespace {

namespace fs = std::filesystem;

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

void expectOneLine(const CommandResult& r) {
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected: " << r.err;
}

// The last line of stderr (progress lines come before an error).
std::string lastLine(const std::string& err) {
    std::string text = err;
    while (!text.empty() && text.back() == '\n') {
        text.pop_back();
    }
    return text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
}

std::set<std::string> filesIn(const std::string& dir) {
    std::set<std::string> names;
    if (fs::exists(dir)) {
        for (const auto& e : fs::recursive_directory_iterator(dir)) {
            names.insert(fs::relative(e.path(), dir).string());
        }
    }
    return names;
}

TEST(MissingPieces, NoEglLibrary) {
    std::string dir = freshDir("missing_egl");
    // LD_PRELOAD splits at spaces, which the checkout's path may have.
    SharedTempDir shared;
    std::string hide = shared.copyIn(CLIPHUD_HIDE_LIBRARY_SO, "libhide_library.so");
    CommandResult r = runCliphud("render --frames 1 --out " + dir + "/out",
                                 kNoDisplay + " CLIPHUD_TEST_HIDE_LIBRARY=libEGL.so LD_PRELOAD=\"" +
                                     hide + "${LD_PRELOAD:+ $LD_PRELOAD}\"");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("cannot load libEGL.so.1 (install libegl1"), std::string::npos) << r.err;
    expectOneLine(r);
    EXPECT_TRUE(filesIn(dir + "/out").empty());
}

TEST(MissingPieces, NoGpuDriverBehindLibEgl) {
    // glvnd's libEGL with no vendor library to load: what a machine without Mesa or a GPU
    // driver looks like.
    std::string dir = freshDir("missing_driver");
    CommandResult r =
        runCliphud("render --frames 1 --out " + dir + "/out",
                   kNoDisplay + " __EGL_VENDOR_LIBRARY_FILENAMES=" + dir + "/no_vendor.json");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("no headless OpenGL 4.5 context: libEGL found no GL driver"),
              std::string::npos)
        << r.err;
    expectOneLine(r);
    EXPECT_TRUE(filesIn(dir + "/out").empty());
}

TEST(MissingPieces, NoDisplayServerForTheViewer) {
    // DISPLAY set, but nothing listens there (the unset case is Cli.ViewerWithoutADisplaySaysSo).
    CommandResult r = runCliphud("view --frames 1", "env -u WAYLAND_DISPLAY DISPLAY=:4093");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("cannot open a window: X11: Failed to open display :4093"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("(GLFW error 0x10008)"), std::string::npos) << r.err;
    expectOneLine(r);
}

TEST(MissingPieces, FoldersGivenAsInputFiles) {
    std::string dir = freshDir("folder_inputs");
    const struct {
        std::string args;
        std::string message;
    } cases[] = {
        {"info " + dir, dir + ": not a glTF scene"},
        {"render --frames 1 --out " + dir + "/o --path " + dir, dir + ": is a directory"},
        {"render --frames 1 --out " + dir + "/o --tracks " + dir, dir + ": is a directory"},
    };
    for (const auto& c : cases) {
        CommandResult r = runCliphud(c.args, kNoDisplay);
        EXPECT_EQ(r.exitCode, 3) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
        expectOneLine(r);
    }
}

// Files the user may not read, as cliphud reports them. As root, which reads anything, cliphud
// runs as nobody (setpriv, from util-linux), who cannot enter a checkout under a private folder
// (a home folder is often 0700; mktemp -d makes one) nor load a library preloaded from there.
// So cliphud, the preloaded libraries and the files are copies in a folder anyone may enter:
// the same binary and libraries run, and stderr holds cliphud's words only.
TEST(MissingPieces, FilesWithoutReadPermission) {
    SharedTempDir shared;
    std::string exe = shared.copyIn(CLIPHUD_EXE, "cliphud");
    std::string preload = preloadCopiedTo(shared);
    std::string dir = shared.path();
    std::string path = dir + "/path.json";
    std::string tracks = dir + "/tracks.json";
    std::string scene = dir + "/scene.gltf";
    std::ofstream(path) << R"({"keys": [{"t": 0, "eye": [0, 1, 5]}]})";
    std::ofstream(tracks) << R"({"objects": []})";
    std::ofstream(scene) << "{}";
    for (const std::string& f : {path, tracks, scene}) {
        fs::permissions(f, fs::perms::none);
    }
    std::string as = geteuid() == 0 ? " setpriv --reuid=65534 --regid=65534 --clear-groups" : "";
    const struct {
        std::string args;
        std::string file;
    } cases[] = {
        {"info " + scene, scene},
        {"render --frames 1 --out " + dir + "/o --path " + path, path},
        {"render --frames 1 --out " + dir + "/o --tracks " + tracks, tracks},
    };
    for (const auto& c : cases) {
        CommandResult r = runShell(kNoDisplay + " " + preload + as + " " + exe + " " + c.args);
        EXPECT_EQ(r.exitCode, 3) << c.args << ": " << r.err;
        EXPECT_NE(r.err.find(c.file + ": cannot "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
        expectOneLine(r);
    }
}

TEST(MissingPieces, OutputFolderThatCannotBeCreated) {
    // A file where a folder is needed (Cli.UnwritableOutputIsARuntimeFailure covers render).
    std::string dir = freshDir("uncreatable_output");
    std::ofstream(dir + "/file") << "x";
    CommandResult r = runCliphud(
        "bench ssr --size 32x18 --frames 4 --only planar --out " + dir + "/file/sub", kNoDisplay);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find(dir + "/file/sub: cannot create the output folder: "), std::string::npos)
        << r.err;
    expectOneLine(r);
}

// A disk of a few KiB: a tmpfs mounted at `full` in a private mount namespace (user
// namespaces let a test do that without root). What cliphud leaves on it is copied to `copy`,
// since the tmpfs goes with the namespace.
struct SmallDisk {
    explicit SmallDisk(const std::string& name)
        : dir(freshDir(name)), full(dir + "/disk"), copy(dir + "/left") {
        fs::create_directories(full);
        fs::create_directories(copy);
    }
    // Exit code 99: the namespace or the mount was refused.
    CommandResult run(int kib, const std::string& args) const {
        std::string script = "mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs " + full +
                             " || exit 99; " + shellQuote(CLIPHUD_EXE) + " " + args +
                             "; rc=$?; cp -a " + full + "/. " + copy + "/; exit $rc";
        return runShell(kNoDisplay + " unshare --user --map-root-user --mount sh -c " +
                        shellQuote(script));
    }
    std::string dir, full, copy;
};

std::string frameName(int i) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", i);
    return name;
}

TEST(MissingPieces, FullDiskWhileWritingFrames) {
    SmallDisk disk("full_disk");
    const std::string& full = disk.full;
    // 320x180 frames of the drive are about 48 KB each: the disk fills after a few.
    CommandResult r = disk.run(200, "render --size 320x180 --path default --frames 40 --out " +
                                        full + "/frames --markers " + full +
                                        "/markers.jsonl --stats " + full + "/stats.json");
    if (r.exitCode == 99) {
        GTEST_SKIP() << "cannot mount a small tmpfs here (no user namespaces): " << r.err;
    }
    EXPECT_EQ(r.exitCode, 1) << r.err;
    std::string last = lastLine(r.err);
    EXPECT_EQ(last.rfind("cliphud: error: " + full + "/", 0), 0u) << last;
    EXPECT_NE(last.find(": cannot write: No space left on device"), std::string::npos) << last;

    // What is left is only what was finished: whole frames 0..k-1, no partial file, and no
    // markers or stats file (they are complete only at the end).
    std::set<std::string> left = filesIn(disk.copy);
    int frames = 0;
    while (left.count(frameName(frames))) {
        ++frames;
    }
    EXPECT_GT(frames, 0);
    EXPECT_LT(frames, 40);
    for (const std::string& name : left) {
        EXPECT_EQ(name.find(".partial"), std::string::npos) << name;
        EXPECT_TRUE(name == "frames" || name.rfind("frames/frame_", 0) == 0) << name;
    }
    EXPECT_EQ(left.size(), std::size_t(frames) + 1) << "frames are numbered without gaps";
    for (int i = 0; i < frames; ++i) {
        Image image = readPng(disk.copy + "/" + frameName(i)); // throws on a truncated file
        EXPECT_EQ(image.width, 320);
        EXPECT_EQ(image.height, 180);
    }
}

TEST(MissingPieces, FullDiskWhileWritingAVideo) {
    if (runShell("command -v ffmpeg").exitCode != 0) {
        GTEST_SKIP() << "ffmpeg is not installed (cliphud says so; Cli tests cover that)";
    }
    SmallDisk disk("full_disk_video");
    // The 90-frame video is about 50 KB.
    CommandResult r = disk.run(24, "render --size 320x180 --path default --frames 90 --out " +
                                       disk.dir + "/frames --video " + disk.full + "/drive.mp4");
    if (r.exitCode == 99) {
        GTEST_SKIP() << "cannot mount a small tmpfs here (no user namespaces): " << r.err;
    }
    EXPECT_EQ(r.exitCode, 1) << r.err;
    std::string last = lastLine(r.err);
    EXPECT_NE(last.find(disk.full + "/drive.mp4"), std::string::npos) << last;
    EXPECT_TRUE(filesIn(disk.copy).empty()) << "no video, complete or partial, is left";
}

} // namespace
} // namespace cliphud::test
