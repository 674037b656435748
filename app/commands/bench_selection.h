#pragma once
// What every `cliphud bench` command does before measuring: pick the configurations that --only
// names (any of its texts within a configuration's name; all of them without --only; a usage
// error naming the command when none matches), and make the output folder (an output error
// naming it when that fails).

#include "app/exit_codes.h"

#include <filesystem>
#include <string>
#include <vector>

namespace cliphud {

template <class Config, class NameOf>
std::vector<Config> selectConfigurations(const std::vector<Config>& grid,
                                         const std::vector<std::string>& only,
                                         const std::string& command, NameOf nameOf) {
    std::vector<Config> chosen;
    for (const Config& c : grid) {
        bool wanted = only.empty();
        for (const std::string& text : only) {
            wanted = wanted || std::string(nameOf(c)).find(text) != std::string::npos;
        }
        if (wanted) {
            chosen.push_back(c);
        }
    }
    if (chosen.empty()) {
        std::string texts;
        for (const std::string& text : only) {
            texts += (texts.empty() ? "'" : ", '") + text + "'";
        }
        throw UsageError(command + ": --only " + texts + " matches no configuration");
    }
    return chosen;
}

inline void createOutputFolder(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        throw OutputError(dir + ": cannot create the output folder: " + ec.message());
    }
}

} // namespace cliphud
