// The settings table: parsing and the messages users see for bad keys and values.

#include "render/settings.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

TEST(Settings, DefaultsComeFromTheTable) {
    Settings s;
    for (const SettingSpec& spec : settingSpecs()) {
        EXPECT_EQ(s.number(spec.key), spec.defaultValue) << spec.key;
        EXPECT_FALSE(spec.help.empty()) << spec.key;
    }
    EXPECT_EQ(s.getInt("render.msaa"), 1);
    EXPECT_TRUE(s.getBool("ssr.enabled"));
}

TEST(Settings, ParsesEachType) {
    Settings s;
    s.set("ssr.enabled", "false");
    EXPECT_FALSE(s.getBool("ssr.enabled"));
    s.assign("ssr.enabled=on");
    EXPECT_TRUE(s.getBool("ssr.enabled"));
    s.set("render.msaa", "8");
    EXPECT_EQ(s.getInt("render.msaa"), 8);
    s.set("ssr.intensity", "0.25");
    EXPECT_FLOAT_EQ(s.getFloat("ssr.intensity"), 0.25f);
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
    EXPECT_EQ(s.getInt("ssr.maxSteps"), 512);
}

} // namespace
} // namespace cliphud::test
