// The renderer's frame graph on a real context: passes that ran, targets that exist, memory
// freed when an effect is turned off, MSAA resolves, and culling.

#include "render/gl/readback.h"
#include "render/renderer.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"
#include "tests/support/image_compare.h"

#include <algorithm>

namespace cliphud::test {
namespace {

class RendererTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        sharedContext().resize(96, 54);
    }
    const FrameStats& frame(FrameSession& session, const Settings& s) {
        session.draw(defaultView(session, s));
        return session.stats();
    }
};

std::vector<std::string> ran(const FrameStats& f) {
    std::vector<std::string> out;
    for (const PassRecord& p : f.passes) {
        if (!p.culled) {
            out.push_back(p.name);
        }
    }
    return out;
}

bool hasTarget(const FrameStats& f, const std::string& name) {
    return std::any_of(f.targets.begin(), f.targets.end(),
                       [&](const TargetRecord& t) { return t.name == name; });
}

Scene matteScene() {
    Scene s = wetRoadScene();
    for (Material& m : s.materials) {
        m.roughness = 0.9f;
        m.transmission.factor = 0.0f; // the car windows: no glass, no scene-colour copy
    }
    return s;
}

TEST_F(RendererTest, MatteSceneRunsNoSsrAndAllocatesNoSsrTarget) {
    auto r = testSession(matteScene());
    Settings s;
    const FrameStats& f = frame(*r, s);
    // The first frame filters the environment once (env-prefilter), then only looks it up.
    EXPECT_EQ(ran(f), (std::vector<std::string>{"env-prefilter", "shadow-cascades", "forward",
                                                "tonemap", "present"}));
    EXPECT_FALSE(hasTarget(f, "normal+roughness"));
    EXPECT_FALSE(hasTarget(f, "hdr + reflections"));
}

TEST_F(RendererTest, TurningSsrOffFreesItsTargets) {
    auto r = testSession(wetRoadScene());
    Settings s;
    const FrameStats on = frame(*r, s); // a copy: the next frame replaces stats()
    // The default method is hiz: its pyramid pass runs before the trace; at the default half
    // resolution the composite resolves the trace's hits to full size itself. The car windows
    // are glass: the scene colour is copied for them to refract.
    EXPECT_EQ(ran(on),
              (std::vector<std::string>{"env-prefilter", "shadow-cascades", "forward",
                                        "transmission-copy", "transmission", "hiz-build",
                                        "ssr-trace", "ssr-composite", "tonemap", "present"}));
    EXPECT_TRUE(hasTarget(on, "hi-z pyramid"));
    EXPECT_TRUE(hasTarget(on, "normal+roughness"));
    std::size_t withSsr = on.poolBytes;
    s.set("ssr.enabled", "false");
    const FrameStats& off = frame(*r, s);
    EXPECT_EQ(ran(off), (std::vector<std::string>{"shadow-cascades", "forward", "transmission-copy",
                                                  "transmission", "tonemap", "present"}));
    EXPECT_FALSE(hasTarget(off, "normal+roughness"));
    EXPECT_FALSE(hasTarget(off, "ssr reflection"));
    EXPECT_FALSE(hasTarget(off, "hi-z pyramid"));
    // A 96x54 RGBA16F target is 41472 bytes; SSR's (normals, specular chroma, composite, the
    // half-resolution hits, the R32F pyramid with its mips) are freed the frame after it is
    // turned off.
    const std::size_t target = 96u * 54u * 8u;
    const std::size_t pyramid = 96u * 54u * 4u; // level 0 alone
    ASSERT_GT(withSsr, off.poolBytes);
    EXPECT_GE(withSsr - off.poolBytes, 3u * target + pyramid);
}

TEST_F(RendererTest, MsaaAddsTheResolveAndMultisampledTargets) {
    auto r = testSession(wetRoadScene());
    Settings s;
    s.set("render.msaa", "4");
    const FrameStats& f = frame(*r, s);
    EXPECT_EQ(ran(f), (std::vector<std::string>{"env-prefilter", "shadow-cascades", "forward",
                                                "transmission-copy", "transmission", "msaa-resolve",
                                                "hiz-build", "ssr-trace", "ssr-composite",
                                                "tonemap", "present"}));
    for (const TargetRecord& t : f.targets) {
        if (t.name == "hdr colour" || t.name == "depth") {
            EXPECT_EQ(t.desc.samples, 4) << t.name;
        }
        if (t.name == "resolved depth") {
            EXPECT_EQ(t.desc.samples, 1);
            EXPECT_EQ(t.desc.format, GLenum(GL_R32F));
        }
    }
    RenderTarget t = sharedContext().target();
    ImageVariety v = measureVariety(gl::readPixels(t.framebuffer, t.width, t.height));
    EXPECT_GT(v.distinctColours, 50);
}

TEST_F(RendererTest, EveryMsaaLevelRendersWithoutErrors) {
    auto r = testSession(wetRoadScene());
    for (const char* samples : {"1", "2", "4", "8"}) {
        Settings s;
        s.set("render.msaa", samples);
        frame(*r, s);
    }
}

TEST_F(RendererTest, FrustumCullingSkipsNodesBehindTheCamera) {
    auto r = testSession(wetRoadScene());
    Settings s;
    const FrameStats culled = frame(*r, s); // a copy: the next frame replaces stats()
    s.set("render.culling", "false");
    const FrameStats& all = frame(*r, s);
    EXPECT_EQ(all.drawsCulled, 0);
    EXPECT_GT(culled.drawsCulled, 0);
    EXPECT_EQ(all.drawsVisible, culled.drawsVisible + culled.drawsCulled);
}

TEST_F(RendererTest, TimingUsesTheSoftwareClockOnLlvmpipe) {
    auto r = testSession(wetRoadScene());
    Settings s;
    s.set("stats.timing", "true");
    const FrameStats& f = frame(*r, s);
    std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer.find("llvmpipe") != std::string::npos) {
        EXPECT_EQ(f.clock, "glfinish-steady-clock");
    }
    for (const PassRecord& p : f.passes) {
        if (!p.culled) {
            EXPECT_GE(p.milliseconds, 0.0) << p.name;
        }
    }
}

// The plan is the one place that decides which passes run: over every SSR method, resolution,
// source, debug view and MSAA, the graph runs exactly the passes the plan marks as running, in
// the plan's order, each with the plan's reason (what `cliphud info` and the stats file print).
TEST_F(RendererTest, TheGraphRunsExactlyThePlannedPasses) {
    const std::vector<std::vector<std::string>> cases = {
        {},
        {"ssr.method=linear"},
        {"ssr.method=refine", "ssr.resolution=full"},
        {"ssr.method=dda", "ssr.debug=difference"},
        {"ssr.method=planar"},
        {"ssr.source=previous", "ssr.debug=steps"},
        {"ssr.stage=fragment", "ssr.resolution=full"},
        {"render.msaa=4", "ssr.method=hiz"},
        {"ssr.enabled=false"},
        {"ssr.roughnessCutoff=0"},
    };
    for (const std::vector<std::string>& assignments : cases) {
        Settings s;
        std::string label;
        for (const std::string& a : assignments) {
            s.assign(a);
            label += a + " ";
        }
        auto r = testSession(wetRoadScene());
        for (int frameIndex = 0; frameIndex < 2; ++frameIndex) { // the second has history
            const FrameStats& f = frame(*r, s);
            std::vector<std::string> planned;
            for (const PassDecision& d : r->plan().decisions) {
                if (d.runs) {
                    planned.push_back(d.pass);
                }
            }
            EXPECT_EQ(ran(f), planned) << label;
            for (const PassRecord& p : f.passes) {
                EXPECT_NE(p.reason.find(r->plan().reason(p.name)), std::string::npos)
                    << label << p.name << ": '" << p.reason << "'";
            }
        }
    }
}

} // namespace
} // namespace cliphud::test
