#include "render/settings.h"

#include "render/printable.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace cliphud {
namespace {

bool parseBool(const std::string& v, bool& out) {
    if (v == "true" || v == "1" || v == "on" || v == "yes") {
        out = true;
        return true;
    }
    if (v == "false" || v == "0" || v == "off" || v == "no") {
        out = false;
        return true;
    }
    return false;
}

bool parseNumber(const std::string& v, double& out) {
    if (v.empty() || std::isspace(static_cast<unsigned char>(v[0]))) {
        return false;
    }
    errno = 0;
    char* end = nullptr;
    out = std::strtod(v.c_str(), &end);
    return end != nullptr && *end == '\0' && errno == 0 && std::isfinite(out);
}

std::string formatNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

std::string formatSettingNumber(double v) {
    return formatNumber(v);
}

const SettingSpec* findSetting(const std::string& key) {
    for (const SettingSpec& s : settingSpecs()) {
        if (s.key == key) {
            return &s;
        }
    }
    return nullptr;
}

namespace {

const SettingSpec& requireSetting(const std::string& key) {
    const SettingSpec* spec = findSetting(key);
    if (spec == nullptr) {
        throw SettingError("unknown setting '" + printable(key) + "'");
    }
    return *spec;
}

} // namespace

Settings::Settings() = default;

void Settings::change(const std::function<void(Options&)>& edit) {
    Options before = mOptions;
    edit(mOptions);
    for (const SettingSpec& s : settingSpecs()) {
        if (s.read(before) != s.read(mOptions)) {
            ++mVersion;
            return;
        }
    }
}

void Settings::store(const SettingSpec& spec, double value) {
    if (spec.read(mOptions) != value) {
        spec.write(mOptions, value);
        ++mVersion;
    }
}

double Settings::number(const std::string& key) const {
    return requireSetting(key).read(mOptions);
}

void Settings::setNumber(const std::string& key, double value) {
    const SettingSpec& spec = requireSetting(key);
    switch (spec.type) {
    case SettingType::Int:
        value = std::round(std::clamp(value, spec.minimum, spec.maximum));
        break;
    case SettingType::Float:
        value = double(float(std::clamp(value, spec.minimum, spec.maximum)));
        break;
    case SettingType::Bool:
        value = value != 0.0 ? 1.0 : 0.0;
        break;
    case SettingType::Choice:
        value = std::clamp(std::floor(value), 0.0, double(spec.choices.size() - 1));
        break;
    }
    store(spec, value);
}

void Settings::set(const std::string& key, const std::string& value) {
    const SettingSpec* spec = findSetting(key);
    if (spec == nullptr) {
        std::string known;
        for (const SettingSpec& s : settingSpecs()) {
            known += (known.empty() ? "" : ", ") + s.key;
        }
        throw SettingError("unknown setting '" + printable(key) + "' (known: " + known + ")");
    }
    double parsed = 0.0;
    switch (spec->type) {
    case SettingType::Bool: {
        bool b = false;
        if (!parseBool(value, b)) {
            throw SettingError(key + ": expected true or false, got '" + printable(value) + "'");
        }
        parsed = b ? 1.0 : 0.0;
        break;
    }
    case SettingType::Int: {
        bool ok = parseNumber(value, parsed) && parsed == std::floor(parsed) &&
                  parsed >= spec->minimum && parsed <= spec->maximum;
        if (ok && !spec->choices.empty()) {
            ok = std::find(spec->choices.begin(), spec->choices.end(), formatNumber(parsed)) !=
                 spec->choices.end();
        }
        if (!ok) {
            std::string accepted = spec->choices.empty()
                                       ? "a whole number from " + formatNumber(spec->minimum) +
                                             " to " + formatNumber(spec->maximum)
                                       : "one of";
            for (const std::string& c : spec->choices) {
                accepted += " " + c;
            }
            throw SettingError(key + ": expected " + accepted + ", got '" + printable(value) + "'");
        }
        break;
    }
    case SettingType::Float:
        if (!parseNumber(value, parsed) || parsed < spec->minimum || parsed > spec->maximum) {
            throw SettingError(key + ": expected a number from " + formatNumber(spec->minimum) +
                               " to " + formatNumber(spec->maximum) + ", got '" + printable(value) +
                               "'");
        }
        break;
    case SettingType::Choice: {
        auto it = std::find(spec->choices.begin(), spec->choices.end(), value);
        if (it == spec->choices.end()) {
            std::string accepted;
            for (const std::string& c : spec->choices) {
                accepted += (accepted.empty() ? "" : ", ") + c;
            }
            throw SettingError(key + ": expected one of " + accepted + ", got '" +
                               printable(value) + "'");
        }
        parsed = double(it - spec->choices.begin());
        break;
    }
    }
    if (spec->type == SettingType::Float) {
        parsed = double(float(parsed));
    }
    store(*spec, parsed);
}

void Settings::assign(const std::string& keyEqualsValue) {
    auto eq = keyEqualsValue.find('=');
    if (eq == std::string::npos || eq == 0) {
        throw SettingError("expected KEY=VALUE, got '" + printable(keyEqualsValue) + "'");
    }
    set(keyEqualsValue.substr(0, eq), keyEqualsValue.substr(eq + 1));
}

std::string Settings::text(const std::string& key) const {
    const SettingSpec& spec = requireSetting(key);
    double v = spec.read(mOptions);
    switch (spec.type) {
    case SettingType::Bool:
        return v != 0.0 ? "true" : "false";
    case SettingType::Choice:
        return spec.choices[std::size_t(v)];
    case SettingType::Int:
        return std::to_string((long long)v); // never "1e+06"
    case SettingType::Float:
        break;
    }
    return formatNumber(v);
}

} // namespace cliphud
