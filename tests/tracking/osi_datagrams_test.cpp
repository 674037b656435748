// OSI over UDP: whole messages, esmini's chunks (int32 counter, negated on the last; uint32
// size; data) put back together, lost, reordered, repeated and oversized chunks dropping their
// message without holding on to it, and a chunked GroundTruth through a live FeedReader.

#include "app/tracking/feed_reader.h"
#include "app/tracking/osi/osi_datagrams.h"
#include "app/tracking/osi/osi_message.h"
#include "app/tracking/osi/proto/osi3_subset.pb.h"
#include "tests/support/udp_sender.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace cliphud {
namespace {

// esmini's framing (OSIReporter.cpp): counter 1, 2, ...; the last one negated.
std::vector<std::string> chunk(const std::string& message, std::size_t size = 8192) {
    std::vector<std::string> out;
    int counter = 1;
    for (std::size_t at = 0; at < message.size() || out.empty(); at += size, ++counter) {
        const std::string part = message.substr(at, size);
        const bool last = at + size >= message.size();
        const std::int32_t c = last ? -counter : counter;
        const auto n = std::uint32_t(part.size());
        std::string d(8, '\0');
        for (int i = 0; i < 4; ++i) {
            d[std::size_t(i)] = char(std::uint32_t(c) >> (8 * i) & 0xff);
            d[std::size_t(4 + i)] = char(n >> (8 * i) & 0xff);
        }
        out.push_back(d + part);
    }
    return out;
}

std::string bigGroundTruth(int objects, int seconds = 1) {
    osi3::GroundTruth gt;
    gt.mutable_timestamp()->set_seconds(seconds);
    gt.mutable_host_vehicle_id()->set_value(0);
    for (int i = 0; i < objects; ++i) {
        auto* m = gt.add_moving_object();
        m->mutable_id()->set_value(std::uint64_t(i));
        m->mutable_base()->mutable_position()->set_x(i);
        m->mutable_base()->mutable_position()->set_y(0.5 * i);
        m->mutable_base()->mutable_dimension()->set_length(4.5);
        m->set_type(osi3::MovingObject::TYPE_VEHICLE);
    }
    return gt.SerializeAsString();
}

TEST(OsiDatagrams, WholeMessagesPassThrough) {
    OsiDatagrams d;
    std::string message, error;
    const std::string gt = bigGroundTruth(3);
    ASSERT_TRUE(d.add(gt, message, error));
    EXPECT_EQ(message, gt);
    EXPECT_EQ(error, "");
    // Short ones too (under a header's 8 bytes), and an empty GroundTruth.
    ASSERT_TRUE(d.add(std::string("\x0a\x00", 2), message, error));
    EXPECT_EQ(message, std::string("\x0a\x00", 2));
    ASSERT_TRUE(d.add("", message, error));
    EXPECT_EQ(message, "");
}

TEST(OsiDatagrams, EsminiChunksAreReassembled) {
    const std::string gt = bigGroundTruth(1500); // several 8 KiB chunks
    const std::vector<std::string> chunks = chunk(gt);
    ASSERT_GT(chunks.size(), 3u);
    OsiDatagrams d;
    std::string message, error;
    for (std::size_t i = 0; i + 1 < chunks.size(); ++i) {
        EXPECT_FALSE(d.add(chunks[i], message, error));
        EXPECT_EQ(error, "");
    }
    ASSERT_TRUE(d.add(chunks.back(), message, error));
    EXPECT_EQ(message, gt);
    std::vector<TrackUpdate> out;
    ASSERT_EQ(decodeOsiMessage(message, {}, out), "");
    EXPECT_EQ(out.size(), 1500u);
    // A one-chunk message (counter -1), then the big one again.
    const std::string small = bigGroundTruth(2);
    ASSERT_TRUE(d.add(chunk(small)[0], message, error));
    EXPECT_EQ(message, small);
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        EXPECT_EQ(d.add(chunks[i], message, error), i + 1 == chunks.size());
    }
    EXPECT_EQ(message, gt);
    EXPECT_EQ(d.dropped(), 0u);
}

TEST(OsiDatagrams, LostChunkDropsItsMessageOnly) {
    const std::vector<std::string> first = chunk(bigGroundTruth(1500, 1));
    const std::string secondMessage = bigGroundTruth(1500, 2);
    const std::vector<std::string> second = chunk(secondMessage);
    OsiDatagrams d;
    std::string message, error;
    std::vector<std::string> errors;
    for (std::size_t i = 0; i < first.size(); ++i) {
        if (i == 1) {
            continue; // lost
        }
        EXPECT_FALSE(d.add(first[i], message, error));
        if (!error.empty()) {
            errors.push_back(error);
        }
    }
    // One line for the loss, none for the chunks after it.
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], "OSI chunks: chunk 3 came when chunk 2 was due (lost or out of order); "
                         "message dropped");
    bool done = false;
    for (const std::string& c : second) {
        done = d.add(c, message, error);
        EXPECT_EQ(error, "");
    }
    ASSERT_TRUE(done);
    EXPECT_EQ(message, secondMessage);
    EXPECT_EQ(d.dropped(), 1u);
}

TEST(OsiDatagrams, ReorderedAndRepeatedChunksDropTheMessage) {
    const std::vector<std::string> c = chunk(bigGroundTruth(1500));
    ASSERT_GE(c.size(), 3u);
    OsiDatagrams d;
    std::string message, error;
    EXPECT_FALSE(d.add(c[0], message, error));
    EXPECT_FALSE(d.add(c[2], message, error)); // before chunk 2
    EXPECT_NE(error.find("lost or out of order"), std::string::npos);
    EXPECT_FALSE(d.add(c[1], message, error));
    EXPECT_EQ(error, ""); // already reported: quiet until the next first chunk
    for (std::size_t i = 3; i < c.size(); ++i) {
        EXPECT_FALSE(d.add(c[i], message, error));
    }
    // A repeated chunk 1 restarts; a message whose last chunk never came is reported then.
    EXPECT_FALSE(d.add(c[0], message, error));
    EXPECT_FALSE(d.add(c[0], message, error));
    EXPECT_EQ(error, "OSI chunks: chunk 2 never came; message dropped");
    for (std::size_t i = 1; i < c.size(); ++i) {
        EXPECT_EQ(d.add(c[i], message, error), i + 1 == c.size());
    }
    EXPECT_EQ(d.dropped(), 2u);
}

TEST(OsiDatagrams, StartedMidMessageReportsOnce) {
    const std::vector<std::string> c = chunk(bigGroundTruth(1500));
    OsiDatagrams d;
    std::string message, error;
    EXPECT_FALSE(d.add(c[1], message, error));
    EXPECT_NE(error.find("first chunk was not received"), std::string::npos);
    EXPECT_FALSE(d.add(c[2], message, error));
    EXPECT_EQ(error, "");
}

TEST(OsiDatagrams, OversizedChunkedMessageIsDroppedAndForgotten) {
    OsiDatagrams d;
    std::string message, error;
    const std::string part(60000, 'x');
    std::size_t sent = 0;
    int counter = 1;
    while (error.empty() && sent <= kMaxOsiMessageBytes + part.size()) {
        std::string header(8, '\0');
        for (int i = 0; i < 4; ++i) {
            header[std::size_t(i)] = char(std::uint32_t(counter) >> (8 * i) & 0xff);
            header[std::size_t(4 + i)] = char(std::uint32_t(part.size()) >> (8 * i) & 0xff);
        }
        EXPECT_FALSE(d.add(header + part, message, error));
        sent += part.size();
        ++counter;
    }
    EXPECT_NE(error.find("over the 16 MiB limit"), std::string::npos);
    EXPECT_LE(sent, kMaxOsiMessageBytes + part.size());
}

// A header-like start that does not match the datagram's length is a whole message.
TEST(OsiDatagrams, HeaderNeedsAnExactSize) {
    OsiDatagrams d;
    std::string message, error;
    std::string fake = chunk("abcdefgh")[0] + "extra";
    ASSERT_TRUE(d.add(fake, message, error));
    EXPECT_EQ(message, fake);
}

TEST(OsiFeed, ChunkedGroundTruthOverUdp) {
    UpdateQueue queue;
    FeedSpec spec = parseFeedSpec("osi+udp:9000");
    spec.port = 0; // any free port
    FeedReader reader(spec, queue);
    test::UdpSender sender(reader.port());
    const std::vector<std::string> c = chunk(bigGroundTruth(1500, 5));
    for (const std::string& d : c) {
        ASSERT_TRUE(sender.send(d));
    }
    std::vector<FeedItem> items, all;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (all.size() < 1500 && std::chrono::steady_clock::now() < deadline) {
        if (queue.tryTakeAll(items)) {
            all.insert(all.end(), items.begin(), items.end());
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(all.size(), 1500u);
    EXPECT_EQ(all[42].update.id, "osi:42");
    EXPECT_DOUBLE_EQ(*all[42].update.time, 5.0);
    EXPECT_NEAR(all[42].update.position->z, -42.0f, 1e-4f);
    EXPECT_TRUE(all[0].update.ego);
}

} // namespace
} // namespace cliphud
