#pragma once
// Every run-time setting as one row of a table (settings_table.cpp): a dotted key
// ("ssr.maxSteps"), its type, range, one line of help, and the member of Options it binds
// (options.h). The ImGui panel, `--set key=value`, camera-path events, the stats file,
// `cliphud info --settings` and the README's list walk the rows; code reads the typed members
// through options(). A new setting is one row and the member it binds.

#include "render/options.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cliphud {

enum class SettingType { Bool, Int, Float, Choice };

struct SettingSpec {
    std::string key;
    SettingType type = SettingType::Bool;
    double defaultValue = 0.0; // as number() gives it: bool 0/1, choice an index into choices
    double minimum = 0.0;      // Int and Float
    double maximum = 0.0;
    std::vector<std::string> choices; // Choice: the accepted words; Int: allowed values if set
    std::string help;                 // what it trades, in one line
    // A variant that exists to measure what the alternative costs (`cliphud bench`, --set),
    // not a choice a user should make: the viewer panel leaves it out.
    bool comparisonOnly = false;
    // The bound member, as a number (bool 0/1, choice index, int, float) and back.
    std::function<double(const Options&)> read;
    std::function<void(Options&, double)> write;
};

// The table, in panel order.
const std::vector<SettingSpec>& settingSpecs();
const SettingSpec* findSetting(const std::string& key);

// A bad key or value; the message names the key, what it accepts and what it got.
class SettingError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Settings {
public:
    Settings(); // every setting at its default

    const Options& options() const { return mOptions; }
    // Changes members directly (hotkeys, the viewer); bumps version() when one changed.
    void change(const std::function<void(Options&)>& edit);

    // The generic door, by key, for whatever walks the table. Parses `value` for `key`
    // ("true"/"false"/"1"/"0", numbers, choice words). Throws SettingError.
    void set(const std::string& key, const std::string& value);
    // "key=value", as given to --set.
    void assign(const std::string& keyEqualsValue);
    void setNumber(const std::string& key, double value); // clamped to the range
    double number(const std::string& key) const;          // as SettingSpec::read gives it
    // The value as text, as `set` accepts it.
    std::string text(const std::string& key) const;

    // Bumped by every change, so consumers can tell when to rebuild.
    unsigned version() const { return mVersion; }

private:
    void store(const SettingSpec& spec, double value);
    Options mOptions;
    unsigned mVersion = 0;
};

// The word a choice row uses for an enum value ("hiz" for SsrMethod::HiZ): the row's own words,
// so messages name values as `--set` takes them. Defined for every enum a row binds.
template <class E> const char* settingWord(E value);

// A number as the settings print it ("0.3", "1000").
std::string formatSettingNumber(double value);

} // namespace cliphud
