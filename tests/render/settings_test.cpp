// The settings table: parsing and the messages users see for bad keys and values.

#include "render/settings.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

TEST(Settings, DefaultsComeFromTheTable) {
    Settings s;
    for (const SettingSpec& spec : settingSpecs()) {
        EXPECT_EQ(s.number(spec.key), spec.defaultValue) << spec.key;
        EXPECT_FALSE(spec.help.empty()) << spec.key;
    }
    EXPECT_EQ(s.options().render.msaa, 1);
    EXPECT_TRUE(s.options().ssr.enabled);
}

TEST(Settings, ParsesEachType) {
    Settings s;
    s.set("ssr.enabled", "false");
    EXPECT_FALSE(s.options().ssr.enabled);
    s.assign("ssr.enabled=on");
    EXPECT_TRUE(s.options().ssr.enabled);
    s.set("render.msaa", "8");
    EXPECT_EQ(s.options().render.msaa, 8);
    s.set("ssr.intensity", "0.25");
    EXPECT_FLOAT_EQ(s.options().ssr.intensity, 0.25f);
    EXPECT_EQ(s.text("render.msaa"), "8");
    EXPECT_EQ(s.text("ssr.enabled"), "true");
}

TEST(Settings, RejectsWithAMessageNamingKeyAndAcceptedValues) {
    Settings s;
    struct Case {
        const char* assignment;
        const char* mentions;
    } cases[] = {
        {"ssr.nope=1", "unknown setting 'ssr.nope'"},
        {"render.msaa=3", "one of 1 2 4 8"},
        {"render.msaa=4.5", "render.msaa"},
        {"ssr.enabled=maybe", "expected true or false"},
        {"ssr.intensity=9", "from 0 to 4"},
        {"ssr.intensity=nan", "ssr.intensity"},
        {"ssr.maxSteps=", "ssr.maxSteps"},
        {"=3", "KEY=VALUE"},
        {"ssr.maxSteps", "KEY=VALUE"},
        // Text quoted back stays on one line, whatever bytes the user sent.
        {"ssr.no\npe=1", "unknown setting 'ssr.no\\x0ape'"},
        {"ssr.method=a\rb", "got 'a\\x0db'"},
    };
    for (const Case& c : cases) {
        try {
            s.assign(c.assignment);
            ADD_FAILURE() << c.assignment << " was accepted";
        } catch (const SettingError& e) {
            EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos)
                << c.assignment << ": " << e.what();
        }
    }
}

TEST(Settings, VersionBumpsOnlyOnChange) {
    Settings s;
    unsigned v = s.version();
    s.set("ssr.enabled", "true"); // already true
    EXPECT_EQ(s.version(), v);
    s.set("ssr.enabled", "false");
    EXPECT_EQ(s.version(), v + 1);
}

TEST(Settings, SetNumberClampsToRange) {
    Settings s;
    s.setNumber("ssr.maxSteps", 1e9);
    EXPECT_EQ(s.options().ssr.maxSteps, 512);
}

// A value other than the default that the row accepts, as text.
std::string otherValue(const SettingSpec& spec) {
    switch (spec.type) {
    case SettingType::Bool:
        return spec.defaultValue != 0.0 ? "false" : "true";
    case SettingType::Choice:
        return spec.choices[spec.defaultValue == 0.0 ? 1 : 0];
    case SettingType::Int:
        if (!spec.choices.empty()) {
            return spec.choices.back();
        }
        return std::to_string(int(spec.defaultValue == spec.maximum ? spec.minimum : spec.maximum));
    case SettingType::Float:
        return formatSettingNumber(spec.defaultValue == spec.maximum ? spec.minimum : spec.maximum);
    }
    return "";
}

// Every row's value as text, read through the table from typed options.
std::vector<std::string> allText(const Settings& s) {
    std::vector<std::string> out;
    for (const SettingSpec& spec : settingSpecs()) {
        out.push_back(s.text(spec.key));
    }
    return out;
}

TEST(Settings, EveryRowRoundTripsTextStructText) {
    for (const SettingSpec& spec : settingSpecs()) {
        for (const std::string& value : {Settings().text(spec.key), otherValue(spec)}) {
            Settings s;
            s.set(spec.key, value);
            EXPECT_EQ(s.text(spec.key), value) << spec.key;
            // Through the struct alone: a copy of the options read back by the row.
            Settings copy;
            copy.change([&](Options& o) { o = s.options(); });
            EXPECT_EQ(copy.text(spec.key), value) << spec.key;
        }
    }
}

TEST(Settings, SettingARowChangesExactlyItsMember) {
    const std::vector<std::string> defaults = allText(Settings());
    const auto& table = settingSpecs();
    for (std::size_t i = 0; i < table.size(); ++i) {
        Settings s;
        s.set(table[i].key, otherValue(table[i]));
        const std::vector<std::string> after = allText(s);
        for (std::size_t j = 0; j < table.size(); ++j) {
            if (j == i) {
                EXPECT_NE(after[j], defaults[j]) << table[i].key << " did not change";
            } else {
                EXPECT_EQ(after[j], defaults[j])
                    << "setting " << table[i].key << " changed " << table[j].key;
            }
        }
    }
}

TEST(Settings, RowsBindDistinctMembersAndDefaultsAreTheStructs) {
    const Options defaults;
    std::set<std::string> keys;
    for (const SettingSpec& spec : settingSpecs()) {
        EXPECT_TRUE(keys.insert(spec.key).second) << "duplicate key " << spec.key;
        EXPECT_EQ(spec.read(defaults), spec.defaultValue) << spec.key;
        EXPECT_FALSE(spec.help.empty()) << spec.key;
    }
}

TEST(Settings, TypedMembersFollowTheirRows) {
    Settings s;
    s.set("ssr.method", "dda");
    s.set("overlay.occlusion", "hide");
    s.set("render.msaaDepth", "average");
    s.set("ssr.maxSteps", "17");
    EXPECT_EQ(s.options().ssr.method, SsrMethod::Dda);
    EXPECT_EQ(int(s.options().ssr.method), SSR_METHOD_DDA); // the shader's METHOD value
    EXPECT_EQ(s.options().overlay.occlusion, OcclusionMode::Hide);
    EXPECT_EQ(s.options().render.msaaDepth, MsaaDepth::Average);
    EXPECT_EQ(s.options().ssr.maxSteps, 17);
    unsigned v = s.version();
    s.change([](Options& o) { o.ssr.enabled = !o.ssr.enabled; });
    EXPECT_EQ(s.text("ssr.enabled"), "false");
    EXPECT_EQ(s.version(), v + 1);
    s.change([](Options&) {});
    EXPECT_EQ(s.version(), v + 1) << "no change, no bump";
}

// settingWord names a value with the row's own word, for every choice row.
TEST(Settings, SettingWordIsTheRowsWord) {
    for (const SettingSpec& spec : settingSpecs()) {
        if (spec.type != SettingType::Choice) {
            continue;
        }
        for (const std::string& word : spec.choices) {
            Settings s;
            s.set(spec.key, word);
            const Options& o = s.options();
            const std::map<std::string, std::string> words = {
                {"render.shading", settingWord(o.render.shading)},
                {"render.msaaDepth", settingWord(o.render.msaaDepth)},
                {"ssr.method", settingWord(o.ssr.method)},
                {"ssr.stage", settingWord(o.ssr.stage)},
                {"ssr.resolution", settingWord(o.ssr.resolution)},
                {"ssr.source", settingWord(o.ssr.source)},
                {"ssr.debug", settingWord(o.ssr.debug)},
                {"overlay.occlusion", settingWord(o.overlay.occlusion)},
                {"env.source", settingWord(o.env.source)},
                {"env.irradiance", settingWord(o.env.irradiance)},
                {"bloom.enabled", settingWord(o.bloom.enabled)},
                {"shadows.lights", settingWord(o.shadows.lights)},
            };
            ASSERT_EQ(words.count(spec.key), 1u) << spec.key << " has no settingWord here";
            EXPECT_EQ(words.at(spec.key), word) << spec.key;
        }
    }
}

TEST(Settings, ComparisonVariantsAreMarked) {
    for (const char* key : {"ssr.stage", "render.msaaDepth", "ssr.source"}) {
        ASSERT_NE(findSetting(key), nullptr) << key;
        EXPECT_TRUE(findSetting(key)->comparisonOnly) << key;
    }
    EXPECT_FALSE(findSetting("ssr.method")->comparisonOnly);
    EXPECT_FALSE(findSetting("ssr.enabled")->comparisonOnly);
}

} // namespace
} // namespace cliphud::test
