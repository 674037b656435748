#pragma once
// The subcommands of `cliphud`. Each takes its own arguments (after the subcommand name) and
// returns an exit code; errors are thrown and mapped to exit codes in main.

#include <string>
#include <vector>

namespace cliphud {

int runView(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
int runBenchIbl(const std::vector<std::string>& args);      // `bench ibl`, from runBench
int runBenchLights(const std::vector<std::string>& args);   // `bench lights`, likewise
int runBenchShadows(const std::vector<std::string>& args);  // `bench shadows`, likewise
int runBenchTracking(const std::vector<std::string>& args); // `bench tracking`, likewise
int runBenchFrame(const std::vector<std::string>& args);    // `bench frame`, likewise

} // namespace cliphud
