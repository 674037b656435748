#pragma once
// A subcommand's command line: declared options, positional arguments and generated --help.
// Parsing errors throw UsageError naming the argument.

#include <map>
#include <string>
#include <vector>

namespace cliphud {

struct OptionSpec {
    std::string name;      // without the leading dashes: "size"
    std::string valueName; // "WxH"; empty for a flag
    std::string help;
};

class CommandLine {
public:
    CommandLine(std::string command, std::string positionalUsage, std::string summary,
                std::vector<OptionSpec> options, std::size_t maxPositionals);

    // Throws UsageError. "--help"/"-h" sets helpRequested() and stops parsing.
    void parse(const std::vector<std::string>& args);

    bool helpRequested() const { return mHelp; }
    bool has(const std::string& name) const { return mValues.count(name) != 0; }
    const std::string& value(const std::string& name) const;
    std::string valueOr(const std::string& name, const std::string& fallback) const;
    // Every value given for a repeatable option (like --set), in order.
    std::vector<std::string> values(const std::string& name) const;
    const std::vector<std::string>& positionals() const { return mPositionals; }
    std::string help() const;

private:
    const OptionSpec* find(const std::string& name) const;

    std::string mCommand;
    std::string mPositionalUsage;
    std::string mSummary;
    std::vector<OptionSpec> mOptions;
    std::size_t mMaxPositionals;
    bool mHelp = false;
    std::multimap<std::string, std::string> mValues;
    std::vector<std::string> mPositionals;
};

struct Size {
    int width = 0;
    int height = 0;
};

// "1280x720" -> {1280, 720}; each side 1..16384. `option` names the flag in the error.
Size parseSize(const std::string& option, const std::string& text);
// A whole number in [minimum, maximum].
int parseInt(const std::string& option, const std::string& text, int minimum, int maximum);

} // namespace cliphud
