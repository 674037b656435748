#include "tests/support/run_command.h"

#include "tests/support/read_file.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace cliphud::test {
namespace {

namespace fs = std::filesystem;

// Characters the shell takes apart or expands in an unquoted word.
bool shellSafe(const std::string& text) {
    return text.find_first_of(" \t\n\"'\\$`*?[]#~=%!&;|<>(){}") == std::string::npos;
}

} // namespace

CommandResult runShell(const std::string& command) {
    static int counter = 0;
    fs::path dir = fs::path(CLIPHUD_TEST_OUTPUT_DIR) / "cmd";
    fs::create_directories(dir);
    // Named by pid as well: ctest runs several test processes at once.
    std::string base =
        (dir / (std::to_string(getpid()) + "_" + std::to_string(++counter))).string();
    std::string full = "(" + command + ") >" + shellQuote(base + ".out") + " 2>" +
                       shellQuote(base + ".err") + " </dev/null";
    int status = std::system(full.c_str());
    CommandResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readFile(base + ".out");
    r.err = readFile(base + ".err");
    return r;
}

CommandResult runCliphud(const std::string& args, const std::string& envPrefix) {
    return runShell(envPrefix + " " + shellQuote(CLIPHUD_EXE) + " " + args);
}

std::string freshDir(const std::string& name) {
    fs::path dir = fs::path(CLIPHUD_TEST_OUTPUT_DIR) / name;
    // Each test names its own folder, so parallel test processes never share one.
    fs::remove_all(dir);
    fs::create_directories(dir);
    if (shellSafe(dir.string())) {
        return dir.string();
    }
    // Tests put this folder into shell commands unquoted; below the checkout's own folder the
    // names are ours and safe.
    std::error_code ec;
    fs::path relative = fs::relative(dir, fs::current_path(ec), ec);
    return !ec && !relative.empty() && shellSafe(relative.string()) ? relative.string()
                                                                    : dir.string();
}

std::string shellQuote(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return out + "'";
}

SharedTempDir::SharedTempDir() {
    // Not TMPDIR, which may lie under a private folder or hold spaces.
    char name[] = "/tmp/cliphud-test.XXXXXX";
    if (mkdtemp(name) == nullptr) {
        throw std::runtime_error("cannot create a folder in /tmp");
    }
    mPath = name;
    fs::permissions(mPath, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                               fs::perms::others_read | fs::perms::others_exec);
}

SharedTempDir::~SharedTempDir() {
    std::error_code ec;
    // Tests take read permission away from files in here; removal needs only the folder's.
    fs::remove_all(mPath, ec);
}

std::string SharedTempDir::copyIn(const std::string& file, const std::string& name) const {
    std::string copy = mPath + "/" + name;
    fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
    fs::permissions(copy, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
    return copy;
}

std::string preloadCopiedTo(const SharedTempDir& dir) {
    const char* preload = std::getenv("LD_PRELOAD");
    std::string list = preload == nullptr ? "" : preload;
    std::string copies;
    std::size_t start = 0;
    int index = 0;
    while (start < list.size()) {
        std::size_t end = std::min(list.find_first_of(" :", start), list.size());
        std::string entry = list.substr(start, end - start);
        start = end + 1;
        if (entry.empty()) {
            continue;
        }
        // A bare name is found in the system's folders, which every user may read.
        if (entry.find('/') != std::string::npos) {
            entry = dir.copyIn(entry, "preload" + std::to_string(index++) + "_" +
                                          fs::path(entry).filename().string());
        }
        copies += (copies.empty() ? "" : " ") + entry;
    }
    return copies.empty() ? "" : "LD_PRELOAD=" + shellQuote(copies);
}

} // namespace cliphud::test
