// cliphud: a scene viewer with screen-space road reflections and a clipped-projection HUD.
// Dispatches subcommands and turns every error into one line on stderr and an exit code.

#include "app/commands/commands.h"
#include "app/exit_codes.h"
#include "app/platform/gl_context.h"
#include "render/gl/gl_error.h"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

const char* kUsage = R"(usage: cliphud [COMMAND] [options]

A scene viewer for driving simulators: wet roads with screen-space reflections,
and a HUD that projects tracked objects and clamps off-screen ones to the edge.

commands:
  view [SCENE]     open the viewer window (the default when no command is given)
  render [SCENE]   render frames headless into PNG files (no display needed)
  info [SCENE]     print what a scene holds and the passes it calls for
  bench [ssr|frame|ibl|lights|shadows|tracking]
                   measure what accuracy and scale cost in time (cliphud bench --help)

SCENE is a .gltf or .glb file; without one, the built-in road scene is used.
Run 'cliphud COMMAND --help' for a command's options.

exit codes: 0 ok, 1 runtime failure, 2 usage error, 3 bad input file (--strict: any warning)
)";

void printError(const std::string& text) {
    std::fprintf(stderr, "cliphud: error: %s\n", text.c_str());
}

} // namespace

int main(int argc, char** argv) {
    using namespace cliphud;
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
            std::fputs(kUsage, stdout);
            return kExitOk;
        }
        if (!args.empty() && args[0] == "--version") {
            std::printf("cliphud %s\n", CLIPHUD_VERSION);
            return kExitOk;
        }
        std::string command = "view";
        if (!args.empty() && !args[0].empty() && args[0][0] != '-') {
            command = args[0];
            args.erase(args.begin());
        }
        if (command == "view") {
            return runView(args);
        }
        if (command == "render") {
            return runRender(args);
        }
        if (command == "info") {
            return runInfo(args);
        }
        if (command == "bench") {
            return runBench(args);
        }
        // A scene file given without a command opens the viewer on it.
        if (command.size() > 5 && (command.rfind(".gltf") == command.size() - 5 ||
                                   command.rfind(".glb") == command.size() - 4)) {
            args.insert(args.begin(), command);
            return runView(args);
        }
        throw UsageError("unknown command '" + command + "' (see 'cliphud --help')");
    } catch (const UsageError& e) {
        printError(e.what());
        return kExitUsage;
    } catch (const BadInputError& e) {
        printError(e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        printError(e.what());
        return kExitRuntime;
    }
}
