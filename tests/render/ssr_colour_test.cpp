// Item 6 of issue 15: a coloured F0 (gold, KHR_materials_specular's colour, a tinted coat) tints
// what SSR adds as it tints the environment without SSR. The forward pass writes the specular
// weight as its largest component (normal+roughness alpha) and its chroma (the "specular chroma"
// target, only in frames where SSR runs); the composite multiplies the reflection by both.
//
// The scene: a gold metal mirror (F0 = base colour (1.0, 0.766, 0.336), roughness 0.05, below
// ssr.roughnessCutoff) and a matte green-white board standing on it. On pixels where the hi-z
// trace hit the board, the weight the composite applied is (composite - forward colour) /
// traced colour, per channel. Its channel ratios must be gold's: G/R and B/R within 0.06 above
// F0's (the split sum adds a grey F90 term, small at these view angles for a smooth surface:
// measured 0.774 and 0.359 against F0's 0.766 and 0.336; main applied a grey weight, ratios of
// exactly 1). The planar reference (the mirrored render itself) must give the same ratios within
// 0.02 (measured 0.002 apart: the trace reads a half-float colour at a reconstructed hit, the
// planar pass renders it).

#include "tests/support/gl_test.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace cliphud::test {
namespace {

class SsrColourTest : public GlTest {};

using Readback = std::map<std::string, std::vector<float>>;

const glm::vec3 kGold(1.0f, 0.766f, 0.336f);

// The gold plane at y = 0 and a board (2 x 1.5, facing the camera) standing on it at z = -2.
Scene goldMirrorScene() {
    Material gold;
    gold.name = "gold";
    gold.metallic = 1.0f;
    gold.roughness = 0.05f;
    gold.baseColor = glm::vec4(kGold, 1.0f);
    Scene s = quadScene(glm::vec3(20.0f, 20.0f, 1.0f), glm::vec4(1.0f), &gold);
    s.nodes[0].rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
    Material board;
    board.name = "board";
    board.metallic = 0.0f;
    board.roughness = 0.9f;
    board.baseColor = glm::vec4(0.4f, 0.9f, 0.6f, 1.0f);
    Scene b = quadScene(glm::vec3(2.0f, 1.5f, 1.0f), glm::vec4(1.0f), &board);
    b.meshes[0].primitives[0].material = 1;
    s.materials.push_back(board);
    s.meshes.push_back(b.meshes[0]);
    Node n = b.nodes[0];
    n.name = "board";
    n.mesh = 1;
    n.translation = {0.0f, 1.5f, -2.0f};
    s.nodes.push_back(n);
    s.updateWorldTransforms();
    return s;
}

Camera mirrorCamera() {
    Camera c;
    c.eye = {0.0f, 3.0f, 5.0f};
    c.target = {0.0f, 0.0f, -1.0f};
    return c;
}

Readback render(const std::vector<std::string>& settings) {
    sharedContext().resize(128, 96);
    auto session = testSession(goldMirrorScene());
    Settings s;
    for (const std::string& a : settings) {
        s.assign(a);
    }
    Readback rb{{"hdr colour", {}},
                {"hdr + reflections", {}},
                {"normal+roughness", {}},
                {"ssr reflection", {}},
                {"planar hdr colour", {}}};
    FrameView view = defaultView(*session, s);
    view.camera = mirrorCamera();
    view.readback = &rb;
    session->draw(view);
    return rb;
}

struct Ratios {
    std::size_t pixels = 0;
    glm::dvec2 sum{0.0}; // G/R, B/R of the weight applied
    glm::vec2 mean() const { return pixels ? glm::vec2(sum / double(pixels)) : glm::vec2(-1.0f); }
};

// The weight applied on reflective pixels where `reflection` (rgb) is what was reflected and
// `use(i)` says the pixel reflects the board.
template <typename Use>
Ratios appliedWeight(const Readback& rb, const std::vector<float>& reflection, Use use) {
    Ratios r;
    const std::vector<float>& base = rb.at("hdr colour");
    const std::vector<float>& composite = rb.at("hdr + reflections");
    const std::vector<float>& nr = rb.at("normal+roughness");
    if (base.size() != composite.size() || nr.size() != composite.size() ||
        reflection.size() != composite.size()) {
        ADD_FAILURE() << "readback sizes differ";
        return r;
    }
    for (std::size_t i = 0; i < base.size(); i += 4) {
        if (!(nr[i + 2] < 0.3f) || !use(i)) {
            continue;
        }
        const glm::vec3 refl(reflection[i], reflection[i + 1], reflection[i + 2]);
        if (std::min({refl.r, refl.g, refl.b}) < 0.05f) {
            continue; // too dark for a ratio
        }
        glm::vec3 w;
        for (int c = 0; c < 3; ++c) {
            w[c] = (composite[i + c] - base[i + c]) / refl[c];
        }
        if (!(w.r > 1e-3f)) {
            continue;
        }
        ++r.pixels;
        r.sum += glm::dvec2(w.g / w.r, w.b / w.r);
    }
    return r;
}

TEST_F(SsrColourTest, AGoldMirrorTintsTheTracedReflectionLikeThePlanarReference) {
    const Readback hiz = render({"ssr.method=hiz", "ssr.resolution=full"});
    const std::vector<float>& traced = hiz.at("ssr reflection");
    // Board pixels: confident hits (the board is green-white, the sky above is blue).
    const Ratios t = appliedWeight(hiz, traced, [&](std::size_t i) {
        return traced[i + 3] > 0.99f && traced[i + 1] > traced[i + 2];
    });
    ASSERT_GT(t.pixels, 50u) << "the trace found too little of the board";
    const float gr = kGold.g / kGold.r;
    const float br = kGold.b / kGold.r;
    EXPECT_GE(t.mean().x, gr - 0.02f);
    EXPECT_LE(t.mean().x, gr + 0.06f) << "the traced reflection is not tinted gold (G/R)";
    EXPECT_GE(t.mean().y, br - 0.02f);
    EXPECT_LE(t.mean().y, br + 0.06f) << "the traced reflection is not tinted gold (B/R)";

    const Readback planar = render({"ssr.method=planar"});
    const std::vector<float>& mirrored = planar.at("planar hdr colour");
    const Ratios p = appliedWeight(planar, mirrored, [&](std::size_t i) {
        return mirrored[i + 1] > mirrored[i + 2] && mirrored[i + 1] > mirrored[i];
    });
    ASSERT_GT(p.pixels, 50u);
    EXPECT_NEAR(t.mean().x, p.mean().x, 0.02f);
    EXPECT_NEAR(t.mean().y, p.mean().y, 0.02f);
}

TEST_F(SsrColourTest, TheChromaTargetExistsOnlyInFramesWithSsr) {
    sharedContext().resize(96, 54);
    auto session = testSession(goldMirrorScene());
    auto has = [&](const std::string& name) {
        const FrameStats& f = session->stats();
        return std::any_of(f.targets.begin(), f.targets.end(),
                           [&](const TargetRecord& t) { return t.name == name; });
    };
    for (const char* samples : {"1", "4"}) {
        Settings s;
        s.assign(std::string("render.msaa=") + samples);
        session->draw(defaultView(*session, s));
        EXPECT_TRUE(has("specular chroma")) << samples;
        EXPECT_EQ(has("resolved specular chroma"), std::string(samples) == "4");
        s.assign("ssr.enabled=false");
        session->draw(defaultView(*session, s));
        EXPECT_FALSE(has("specular chroma")) << samples;
        EXPECT_FALSE(has("resolved specular chroma")) << samples;
    }
}

} // namespace
} // namespace cliphud::test
