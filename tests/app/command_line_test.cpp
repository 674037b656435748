// The command-line parser on its own: options, values, positionals and the errors users see.

#include "app/cli/command_line.h"
#include "app/exit_codes.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

CommandLine renderLike() {
    return CommandLine("cliphud render", "[SCENE]", "Renders.",
                       {{"out", "DIR", "folder"},
                        {"size", "WxH", "size"},
                        {"verbose", "", "flag"},
                        {"set", "KEY=VALUE", "setting"}},
                       1);
}

TEST(CommandLine, ValuesFlagsAndPositionals) {
    CommandLine cl = renderLike();
    cl.parse({"scene.gltf", "--out", "dir", "--size=640x360", "--verbose"});
    EXPECT_EQ(cl.value("out"), "dir");
    EXPECT_EQ(cl.value("size"), "640x360");
    EXPECT_TRUE(cl.has("verbose"));
    ASSERT_EQ(cl.positionals().size(), 1u);
    EXPECT_EQ(cl.positionals()[0], "scene.gltf");
    EXPECT_EQ(cl.valueOr("missing", "fallback"), "fallback");
}

TEST(CommandLine, RepeatedOptionsKeepOrderAndLastWins) {
    CommandLine cl = renderLike();
    cl.parse({"--set", "a=1", "--set", "b=2", "--out", "x", "--out", "y"});
    EXPECT_EQ(cl.values("set"), (std::vector<std::string>{"a=1", "b=2"}));
    EXPECT_EQ(cl.value("out"), "y");
}

TEST(CommandLine, DoubleDashEndsOptions) {
    CommandLine cl = renderLike();
    cl.parse({"--", "--weird-name.gltf"});
    EXPECT_EQ(cl.positionals()[0], "--weird-name.gltf");
}

TEST(CommandLine, HelpWinsOverLaterArguments) {
    CommandLine cl = renderLike();
    cl.parse({"--help", "--bogus", "a", "b"});
    EXPECT_TRUE(cl.helpRequested());
    // An unknown option before --help is still reported.
    EXPECT_THROW(renderLike().parse({"--bogus", "--help"}), UsageError);
}

TEST(CommandLine, Errors) {
    EXPECT_THROW(renderLike().parse({"--nope"}), UsageError);
    EXPECT_THROW(renderLike().parse({"-x"}), UsageError);
    EXPECT_THROW(renderLike().parse({"--out"}), UsageError);
    EXPECT_THROW(renderLike().parse({"--verbose=1"}), UsageError);
    EXPECT_THROW(renderLike().parse({"a.gltf", "b.gltf"}), UsageError);
    CommandLine cl = renderLike();
    cl.parse({});
    EXPECT_THROW(cl.value("out"), UsageError);
}

TEST(CommandLine, HelpListsEveryOption) {
    CommandLine cl = renderLike();
    cl.parse({"--help"});
    EXPECT_TRUE(cl.helpRequested());
    std::string help = cl.help();
    for (const char* s : {"usage: cliphud render [options] [SCENE]", "--out DIR", "--size WxH",
                          "--verbose", "--help"}) {
        EXPECT_NE(help.find(s), std::string::npos) << s << "\n" << help;
    }
}

TEST(ParseSize, AcceptsAndRejects) {
    Size s = parseSize("size", "1920x1080");
    EXPECT_EQ(s.width, 1920);
    EXPECT_EQ(s.height, 1080);
    EXPECT_EQ(parseSize("size", "1x1").width, 1);
    for (const char* bad : {"", "x", "1920", "1920x", "x1080", "0x10", "10x0", "-5x5", "5x5x5",
                            "99999x10", "1e3x10", "12by7", " 10x10"}) {
        EXPECT_THROW(parseSize("size", bad), UsageError) << bad;
    }
}

TEST(ParseInt, RangeAndGarbage) {
    EXPECT_EQ(parseInt("frames", "42", 1, 100), 42);
    EXPECT_THROW(parseInt("frames", "0", 1, 100), UsageError);
    EXPECT_THROW(parseInt("frames", "101", 1, 100), UsageError);
    EXPECT_THROW(parseInt("frames", "4x", 1, 100), UsageError);
    EXPECT_THROW(parseInt("frames", "99999999999999999999", 1, 100), UsageError);
    try {
        parseInt("frames", "abc", 1, 100);
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("'abc'"), std::string::npos);
    }
}

} // namespace
} // namespace cliphud::test
