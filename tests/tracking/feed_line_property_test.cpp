// parseFeedLine against many generated lines (a fixed seed, so a failure reproduces): random
// bytes and byte-level mutations of valid lines. Whatever comes in, it returns (never throws or
// crashes), an error is one non-empty line, and an accepted update holds only values the rest
// of the program can use: a non-empty id, finite numbers, non-negative extents.

#include "app/tracking/feed_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace cliphud {
namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void checkInvariants(const std::string& line) {
    FeedLine l;
    ASSERT_NO_THROW(l = parseFeedLine(line)) << line;
    switch (l.kind) {
    case FeedLine::Kind::Error:
        EXPECT_FALSE(l.error.empty()) << line;
        EXPECT_EQ(l.error.find('\n'), std::string::npos) << line << " -> " << l.error;
        break;
    case FeedLine::Kind::Update: {
        const TrackUpdate& u = l.updates.at(0);
        EXPECT_FALSE(u.id.empty()) << line;
        if (u.position) {
            EXPECT_TRUE(finite(*u.position)) << line;
        }
        if (u.halfExtent) {
            EXPECT_TRUE(finite(*u.halfExtent)) << line;
            EXPECT_GE(std::min({u.halfExtent->x, u.halfExtent->y, u.halfExtent->z}), 0.0f);
        }
        if (u.colour) {
            EXPECT_TRUE(finite(glm::vec3(*u.colour)) && std::isfinite(u.colour->w)) << line;
        }
        EXPECT_FALSE(u.position && u.node) << line;
        EXPECT_FALSE(u.remove && (u.position || u.label || u.node)) << line;
        break;
    }
    case FeedLine::Kind::Blank:
        EXPECT_EQ(line.find_first_not_of(" \t\r\n"), std::string::npos) << line;
        break;
    }
}

TEST(FeedLineProperty, RandomBytesNeverCrashAndErrorsAreOneLine) {
    std::mt19937 rng(20261213);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> length(0, 200);
    for (int i = 0; i < 20000; ++i) {
        std::string line(std::size_t(length(rng)), '\0');
        for (char& c : line) {
            c = char(byte(rng));
        }
        checkInvariants(line);
    }
}

TEST(FeedLineProperty, MutatedValidLinesKeepTheInvariants) {
    const std::string seeds[] = {
        R"({"id": "car7", "label": "Car 7", "kind": "vehicle", "priority": 3,)"
        R"( "colour": [1, 0.5, 0], "position": [1.5, 0, -40], "halfExtent": [0.9, 0.7, 2.2]})",
        R"({"id": "car7", "position": [1e38, -3.4e38, 0.000001]})",
        R"({"id": "car7", "remove": true})",
        R"({"id": "x", "node": "van white", "priority": -2})",
    };
    const char alphabet[] = "{}[]\",:.-+eE0123456789 truefalsnl\\\n\r\tidpositionremove";
    std::mt19937 rng(7);
    int accepted = 0;
    for (const std::string& seed : seeds) {
        checkInvariants(seed);
        ASSERT_EQ(parseFeedLine(seed).kind, FeedLine::Kind::Update) << seed;
        for (int i = 0; i < 5000; ++i) {
            std::string line = seed;
            int edits = 1 + int(rng() % 4);
            for (int e = 0; e < edits && !line.empty(); ++e) {
                std::size_t at = rng() % line.size();
                char c = alphabet[rng() % (sizeof alphabet - 1)];
                switch (rng() % 3) {
                case 0:
                    line[at] = c;
                    break;
                case 1:
                    line.insert(at, 1, c);
                    break;
                default:
                    line.erase(at, 1);
                }
            }
            checkInvariants(line);
            accepted += parseFeedLine(line).kind == FeedLine::Kind::Update ? 1 : 0;
        }
    }
    // The mutations must reach the field checks, not only the JSON parser's errors.
    EXPECT_GT(accepted, 100);
}

} // namespace
} // namespace cliphud
