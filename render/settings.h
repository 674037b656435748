#pragma once
// Every run-time setting as one row of a table: a dotted key ("ssr.maxSteps"), its type, default,
// range and one line of help. The same table feeds the ImGui panel, `--set key=value`, camera
// path events, the stats file and the README's settings list, so a new setting is one row.

#include <stdexcept>
#include <string>
#include <vector>

namespace cliphud {

enum class SettingType { Bool, Int, Float, Choice };

struct SettingSpec {
    std::string key;
    SettingType type;
    double defaultValue;  // bool: 0/1; choice: index into choices
    double minimum = 0.0; // Int and Float
    double maximum = 0.0;
    std::vector<std::string> choices; // Choice: the accepted words; Int: allowed values if set
    std::string help;                 // what it trades, in one line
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

    bool getBool(const std::string& key) const;
    int getInt(const std::string& key) const;
    float getFloat(const std::string& key) const;
    const std::string& getChoice(const std::string& key) const;

    // Parses `value` for `key` ("true"/"false"/"1"/"0", numbers, choice words). Throws
    // SettingError.
    void set(const std::string& key, const std::string& value);
    // "key=value", as given to --set.
    void assign(const std::string& keyEqualsValue);
    void setNumber(const std::string& key, double value); // clamped to the range
    double number(const std::string& key) const;          // raw stored value
    // The value as text, as `set` accepts it.
    std::string text(const std::string& key) const;

    // Bumped by every change, so consumers can tell when to rebuild.
    unsigned version() const { return mVersion; }

private:
    std::size_t index(const std::string& key, SettingType expected) const;
    std::vector<double> mValues;
    unsigned mVersion = 0;
};

} // namespace cliphud
