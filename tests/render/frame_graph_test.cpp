// The frame graph on its own, without GL: culling of passes nobody consumes and the lifetimes
// that decide when targets exist.

#include "render/graph/frame_graph.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

const TextureDesc kColour{GL_RGBA16F, 64, 32, 1, 1};

TEST(FrameGraph, PassesFeedingNoOutputAreCulled) {
    FrameGraph g;
    ResourceId out = g.importTarget("output", kColour, 0, 0);
    ResourceId a = -1;
    ResourceId debug = -1;
    g.addPass("scene", "", [&](PassBuilder& b) {
        a = b.create("a", kColour);
        return PassExecute();
    });
    g.addPass("debug view", "", [&](PassBuilder& b) {
        b.read(a);
        debug = b.create("debug", kColour); // nobody reads it
        return PassExecute();
    });
    g.addPass("present", "", [&](PassBuilder& b) {
        b.read(a);
        b.write(out);
        b.markOutput();
        return PassExecute();
    });
    g.compile();
    EXPECT_EQ(g.passesRun(), (std::vector<std::string>{"scene", "present"}));
    EXPECT_TRUE(g.passes()[1].culled);
    // The culled pass's target is never used, so it never exists.
    EXPECT_EQ(g.targets()[std::size_t(debug)].firstPass, -1);
    EXPECT_EQ(g.peakTransientBytes(), kColour.byteSize());
}

TEST(FrameGraph, CullingPropagatesUpstream) {
    FrameGraph g;
    ResourceId x = -1;
    g.addPass("producer", "", [&](PassBuilder& b) {
        x = b.create("x", kColour);
        return PassExecute();
    });
    g.addPass("consumer", "", [&](PassBuilder& b) {
        b.read(x);
        b.create("y", kColour);
        return PassExecute();
    });
    g.compile();
    EXPECT_TRUE(g.passesRun().empty()); // no output: nothing needs to run
}

TEST(FrameGraph, LifetimesSpanFirstToLastUse) {
    FrameGraph g;
    ResourceId out = g.importTarget("output", kColour, 0, 0);
    ResourceId a = -1;
    ResourceId b2 = -1;
    g.addPass("p0", "", [&](PassBuilder& b) {
        a = b.create("a", kColour);
        return PassExecute();
    });
    g.addPass("p1", "", [&](PassBuilder& b) {
        b.read(a);
        b2 = b.create("b", kColour);
        return PassExecute();
    });
    g.addPass("p2", "", [&](PassBuilder& b) {
        b.read(b2);
        b.write(out);
        b.markOutput();
        return PassExecute();
    });
    g.compile();
    EXPECT_EQ(g.targets()[std::size_t(a)].firstPass, 0);
    EXPECT_EQ(g.targets()[std::size_t(a)].lastPass, 1);
    EXPECT_EQ(g.targets()[std::size_t(b2)].firstPass, 1);
    EXPECT_EQ(g.targets()[std::size_t(b2)].lastPass, 2);
    // During p1 both are alive; in p0 and p2 only one.
    EXPECT_EQ(g.peakTransientBytes(), 2 * kColour.byteSize());
}

TEST(FrameGraph, UnknownResourceIsAnError) {
    FrameGraph g;
    EXPECT_ANY_THROW(g.addPass("bad", "", [&](PassBuilder& b) {
        b.read(42);
        return PassExecute();
    }));
}

TEST(TextureDesc, ByteSizeCountsSamplesAndLevels) {
    EXPECT_EQ((TextureDesc{GL_RGBA16F, 10, 10, 4, 1}.byteSize()), 10u * 10u * 8u * 4u);
    EXPECT_EQ((TextureDesc{GL_R32F, 4, 4, 1, 3}.byteSize()), (16u + 4u + 1u) * 4u);
}

} // namespace
} // namespace cliphud::test
