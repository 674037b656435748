#include "tests/support/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cliphud::test {
namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

CommandResult runShell(const std::string& command) {
    static int counter = 0;
    std::filesystem::path dir = std::filesystem::path(CLIPHUD_TEST_OUTPUT_DIR) / "cmd";
    std::filesystem::create_directories(dir);
    // Named by pid as well: ctest runs several test processes at once.
    std::string base =
        (dir / (std::to_string(getpid()) + "_" + std::to_string(++counter))).string();
    std::string full = "(" + command + ") >" + base + ".out 2>" + base + ".err </dev/null";
    int status = std::system(full.c_str());
    CommandResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    return r;
}

CommandResult runCliphud(const std::string& args, const std::string& envPrefix) {
    return runShell(envPrefix + " " + CLIPHUD_EXE + " " + args);
}

std::string freshDir(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(CLIPHUD_TEST_OUTPUT_DIR) / name;
    // Each test names its own folder, so parallel test processes never share one.
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

} // namespace cliphud::test
