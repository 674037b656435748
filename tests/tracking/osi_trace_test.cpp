// OSI trace files: length-prefixed messages written and read back, and the broken files:
// truncated inside a length or a message, a length prefix far over the limit (refused without
// allocating it), a gzip-compressed trace.

#include "app/tracking/osi/osi_message.h"
#include "app/tracking/osi/osi_trace.h"

#include <gtest/gtest.h>

#include <sstream>

namespace cliphud {
namespace {

using Result = OsiTraceReader::Result;

TEST(OsiTrace, WrittenMessagesReadBack) {
    std::stringstream file;
    OsiTraceWriter writer(file);
    const std::vector<std::string> messages = {"first", "", std::string(3'000'000, 'm'), "last"};
    for (const std::string& m : messages) {
        ASSERT_TRUE(writer.write(m));
    }
    // The framing is OSI's: a 4-byte little-endian length, then the bytes.
    EXPECT_EQ(file.str().substr(0, 9), std::string("\x05\x00\x00\x00"
                                                   "first",
                                                   9));
    OsiTraceReader reader(file);
    std::string message, error;
    for (const std::string& m : messages) {
        ASSERT_EQ(reader.next(message, error), Result::Message) << error;
        EXPECT_EQ(message, m);
    }
    EXPECT_EQ(reader.next(message, error), Result::End);
    EXPECT_EQ(reader.offset(), file.str().size());
}

TEST(OsiTrace, TruncatedFilesAreErrors) {
    std::stringstream whole;
    OsiTraceWriter writer(whole);
    ASSERT_TRUE(writer.write("0123456789"));
    ASSERT_TRUE(writer.write("abcdefghij"));
    const std::string bytes = whole.str();
    {
        std::istringstream file(bytes.substr(0, 14 + 2)); // 2 bytes of the second prefix
        OsiTraceReader reader(file);
        std::string message, error;
        ASSERT_EQ(reader.next(message, error), Result::Message);
        ASSERT_EQ(reader.next(message, error), Result::Error);
        EXPECT_EQ(error, "message at byte 14: the file ends inside its 4-byte length");
        EXPECT_EQ(reader.next(message, error), Result::Error); // and stays so
    }
    {
        std::istringstream file(bytes.substr(0, 14 + 4 + 3));
        OsiTraceReader reader(file);
        std::string message, error;
        ASSERT_EQ(reader.next(message, error), Result::Message);
        ASSERT_EQ(reader.next(message, error), Result::Error);
        EXPECT_EQ(error, "message at byte 14: the file ends 3 bytes into its 10");
        EXPECT_EQ(message, "");
    }
}

TEST(OsiTrace, HugeLengthPrefixIsRefused) {
    std::istringstream file(std::string("\xff\xff\xff\xff", 4) + "tiny");
    OsiTraceReader reader(file);
    std::string message, error;
    ASSERT_EQ(reader.next(message, error), Result::Error);
    EXPECT_EQ(error, "message at byte 0: a length of 4294967295 bytes, over the 16 MiB limit "
                     "(not an OSI trace?)");
    EXPECT_LT(message.capacity(), std::size_t(1) << 20);
}

// A length under the limit in a short file reads what is there, in pieces.
TEST(OsiTrace, LyingLengthInAShortFileCostsWhatTheFileHolds) {
    const std::uint32_t n = std::uint32_t(kMaxOsiMessageBytes);
    std::string prefix(4, '\0');
    for (int i = 0; i < 4; ++i) {
        prefix[std::size_t(i)] = char(n >> (8 * i) & 0xff);
    }
    std::istringstream file(prefix + "short");
    OsiTraceReader reader(file);
    std::string message, error;
    ASSERT_EQ(reader.next(message, error), Result::Error);
    EXPECT_EQ(error, "message at byte 0: the file ends 5 bytes into its 16777216");
    EXPECT_LE(message.capacity(), std::size_t(2) << 20);
}

TEST(OsiTrace, GzipIsRecognised) {
    std::istringstream file(std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00", 8));
    OsiTraceReader reader(file);
    std::string message, error;
    ASSERT_EQ(reader.next(message, error), Result::Error);
    EXPECT_EQ(error, "gzip-compressed OSI trace: unpack it first (gunzip)");
}

TEST(OsiTrace, EmptyFileEndsAtOnce) {
    std::istringstream file("");
    OsiTraceReader reader(file);
    std::string message, error;
    EXPECT_EQ(reader.next(message, error), Result::End);
}

} // namespace
} // namespace cliphud
