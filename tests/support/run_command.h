#pragma once
// Runs the cliphud executable (or any shell command) from a test and captures what it printed.
//
// The checkout may lie anywhere: under a folder only its owner may enter (a home folder is often
// 0700) and on a path with spaces. Commands are shell text, so every path in one must be quoted
// (shellQuote) or be a spelling without such characters (freshDir gives one).

#include <string>

namespace cliphud::test {

struct CommandResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// `command` is run by /bin/sh; stdout and stderr are captured separately.
CommandResult runShell(const std::string& command);

// The cliphud binary under test with `args` appended (already shell-quoted by the caller).
CommandResult runCliphud(const std::string& args, const std::string& envPrefix = "");

// A fresh empty folder under the test output folder, spelled so that it can go into a shell
// command as it is: relative to the working folder when the absolute path holds characters the
// shell would split or expand (the test and the commands it runs share that folder).
std::string freshDir(const std::string& name);

// `text` as one shell word: 'my clone/x' (with ' written as '\'').
std::string shellQuote(const std::string& text);

// A fresh folder that every user may enter and read, on a path without spaces, wherever the
// checkout lies: for commands run as another user, and for LD_PRELOAD (which splits at spaces
// and colons). Removed with everything in it when the object goes.
class SharedTempDir {
public:
    SharedTempDir();
    ~SharedTempDir();
    SharedTempDir(const SharedTempDir&) = delete;
    SharedTempDir& operator=(const SharedTempDir&) = delete;

    const std::string& path() const { return mPath; }
    // Copies `file` in (an executable stays executable) and returns the copy's path.
    std::string copyIn(const std::string& file, const std::string& name) const;

private:
    std::string mPath;
};

// The current LD_PRELOAD with each library copied into `dir`, as an `LD_PRELOAD=...` shell word
// (empty when nothing is preloaded): the same libraries, loadable by any user from any path.
std::string preloadCopiedTo(const SharedTempDir& dir);

} // namespace cliphud::test
