// --feed for OSI: the axes= and message= options on osi+udp: and file:PATH.osi, a trace's
// message type from OSI's file naming convention, and names that parse back to the same spec.

#include "app/exit_codes.h"
#include "app/tracking/feed_spec.h"

#include <gtest/gtest.h>

namespace cliphud {
namespace {

TEST(OsiFeedSpec, DefaultsAndOptions) {
    FeedSpec plain = parseFeedSpec("osi+udp:48198");
    EXPECT_EQ(plain.format, FeedSpec::Format::Osi);
    EXPECT_EQ(plain.port, 48198);
    EXPECT_EQ(plain.address, "127.0.0.1");
    EXPECT_EQ(osiAxesText(plain.osi.toScene), "-z-x+y");
    EXPECT_EQ(plain.osi.message, OsiOptions::Message::Auto);
    EXPECT_EQ(plain.name(), "osi+udp:48198");

    FeedSpec s = parseFeedSpec("osi+udp:0.0.0.0:9000,axes=+x-z+y,message=sensorview");
    EXPECT_EQ(s.address, "0.0.0.0");
    EXPECT_EQ(s.port, 9000);
    EXPECT_EQ(osiAxesText(s.osi.toScene), "+x-z+y");
    EXPECT_EQ(s.osi.message, OsiOptions::Message::SensorView);
    EXPECT_EQ(s.name(), "osi+udp:0.0.0.0:9000,axes=+x-z+y,message=sensorview");
    FeedSpec again = parseFeedSpec(s.name());
    EXPECT_EQ(again.osi.toScene, s.osi.toScene);
    EXPECT_EQ(again.osi.message, s.osi.message);
}

TEST(OsiFeedSpec, TraceFiles) {
    FeedSpec f = parseFeedSpec("file:runs/drive,1.osi,axes=+x-z+y");
    EXPECT_EQ(f.format, FeedSpec::Format::Osi);
    EXPECT_EQ(f.path, "runs/drive,1.osi");
    EXPECT_EQ(osiAxesText(f.osi.toScene), "+x-z+y");
    FeedSpec sv = parseFeedSpec("file:/t/20210818T150542Z_sv_3.1.2_3.0.0_1523_highway.osi");
    EXPECT_EQ(sv.osi.message, OsiOptions::Message::SensorView);
    FeedSpec gt = parseFeedSpec("file:20210818T150542Z_gt_3.8.0_3.21.12_10_x.osi");
    EXPECT_EQ(gt.osi.message, OsiOptions::Message::GroundTruth);
    FeedSpec forced = parseFeedSpec("file:20210818T150542Z_gt_3.8.0_3.21.12_10_x.osi,message=auto");
    EXPECT_EQ(forced.osi.message, OsiOptions::Message::Auto);
    EXPECT_EQ(parseFeedSpec("file:my_svg_drive.osi").osi.message, OsiOptions::Message::Auto);
    // A JSON replay keeps its commas.
    EXPECT_EQ(parseFeedSpec("file:a,b.jsonl").path, "a,b.jsonl");
}

TEST(OsiFeedSpec, BadOptionsAreUsageErrors) {
    EXPECT_THROW(parseFeedSpec("osi+udp:9000,axes=+x+y+y"), UsageError);
    EXPECT_THROW(parseFeedSpec("osi+udp:9000,message=sensordata"), UsageError);
    EXPECT_THROW(parseFeedSpec("file:run.jsonl,axes=+x-z+y"), UsageError);
    EXPECT_THROW(parseFeedSpec("udp:9000,axes=+x-z+y"), UsageError);
    try {
        parseFeedSpec("osi+udp:9000,axes=up");
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--feed: axes: expected"), std::string::npos);
    }
}

} // namespace
} // namespace cliphud
