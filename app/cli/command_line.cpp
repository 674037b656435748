#include "app/cli/command_line.h"

#include "app/exit_codes.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace cliphud {

CommandLine::CommandLine(std::string command, std::string positionalUsage, std::string summary,
                         std::vector<OptionSpec> options, std::size_t maxPositionals)
    : mCommand(std::move(command)), mPositionalUsage(std::move(positionalUsage)),
      mSummary(std::move(summary)), mOptions(std::move(options)), mMaxPositionals(maxPositionals) {}

const OptionSpec* CommandLine::find(const std::string& name) const {
    for (const OptionSpec& o : mOptions) {
        if (o.name == name) {
            return &o;
        }
    }
    return nullptr;
}

void CommandLine::parse(const std::vector<std::string>& args) {
    bool onlyPositionals = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (!onlyPositionals && (arg == "--help" || arg == "-h")) {
            mHelp = true;
            return;
        }
        if (!onlyPositionals && arg == "--") {
            onlyPositionals = true;
            continue;
        }
        if (!onlyPositionals && arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
            std::string name = arg.substr(2);
            std::string value;
            bool inlineValue = false;
            if (auto eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                inlineValue = true;
            }
            const OptionSpec* spec = find(name);
            if (spec == nullptr) {
                throw UsageError(mCommand + ": unknown option '--" + name + "' (see '" + mCommand +
                                 " --help')");
            }
            if (spec->valueName.empty()) {
                if (inlineValue) {
                    throw UsageError(mCommand + ": option '--" + name + "' takes no value");
                }
            } else if (!inlineValue) {
                if (i + 1 >= args.size()) {
                    throw UsageError(mCommand + ": option '--" + name + "' needs a value (" +
                                     spec->valueName + ")");
                }
                value = args[++i];
            }
            mValues.emplace(name, value);
            continue;
        }
        if (!onlyPositionals && arg.size() > 1 && arg[0] == '-') {
            throw UsageError(mCommand + ": unknown option '" + arg + "' (see '" + mCommand +
                             " --help')");
        }
        if (mPositionals.size() >= mMaxPositionals) {
            throw UsageError(mCommand + ": unexpected argument '" + arg + "'");
        }
        mPositionals.push_back(arg);
    }
}

const std::string& CommandLine::value(const std::string& name) const {
    auto range = mValues.equal_range(name);
    if (range.first == range.second) {
        throw UsageError(mCommand + ": option '--" + name + "' is required");
    }
    return std::prev(range.second)->second; // the last one given wins
}

std::string CommandLine::valueOr(const std::string& name, const std::string& fallback) const {
    return has(name) ? value(name) : fallback;
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
    std::vector<std::string> out;
    auto range = mValues.equal_range(name);
    for (auto it = range.first; it != range.second; ++it) {
        out.push_back(it->second);
    }
    return out;
}

std::string CommandLine::help() const {
    std::ostringstream out;
    out << "usage: " << mCommand;
    if (!mOptions.empty()) {
        out << " [options]";
    }
    if (!mPositionalUsage.empty()) {
        out << " " << mPositionalUsage;
    }
    out << "\n\n" << mSummary << "\n";
    if (!mOptions.empty()) {
        out << "\noptions:\n";
        for (const OptionSpec& o : mOptions) {
            std::string left = "  --" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
            out << left;
            out << std::string(left.size() < 26 ? 26 - left.size() : 1, ' ') << o.help << "\n";
        }
        out << "  --help                  show this help\n";
    }
    return out.str();
}

int parseInt(const std::string& option, const std::string& text, int minimum, int maximum) {
    errno = 0;
    char* end = nullptr;
    long v = std::strtol(text.c_str(), &end, 10);
    // strtol skips leading blanks and takes '+'; a command-line number should be just digits.
    bool digitsOnly = !text.empty() && (std::isdigit(static_cast<unsigned char>(text[0])) ||
                                        (text[0] == '-' && text.size() > 1));
    if (!digitsOnly || end == nullptr || *end != '\0' || errno != 0 || v < minimum || v > maximum) {
        throw UsageError("--" + option + ": expected a whole number from " +
                         std::to_string(minimum) + " to " + std::to_string(maximum) + ", got '" +
                         text + "'");
    }
    return int(v);
}

Size parseSize(const std::string& option, const std::string& text) {
    auto x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 >= text.size()) {
        throw UsageError("--" + option + ": expected WIDTHxHEIGHT like 1280x720, got '" + text +
                         "'");
    }
    Size s;
    s.width = parseInt(option, text.substr(0, x), 1, 16384);
    s.height = parseInt(option, text.substr(x + 1), 1, 16384);
    return s;
}

} // namespace cliphud
