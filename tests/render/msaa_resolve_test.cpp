// MSAA and screen-space reflections: the resolve hands the SSR passes a depth that some surface
// really has at that pixel (the closest sample), never an average of a foreground and a
// background sample. An averaged depth is a surface hanging in the air along every silhouette;
// rays hit it and the reflection grows a halo there. Checked against the single-sample render
// of the same view, looking up at a lamp against the sky: along its silhouette every resolved
// depth is the sky or within 2% of the distance of a real surface at that pixel or a neighbour;
// and the reflections traced against it hit where the single-sample render's do.

#include "render/renderer.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 90;

class MsaaResolve : public GlTest {};

// Looking up at the first lamp post's arm and head (x = 5.5, z = 10, 7 m up): its silhouette
// against the sky, where the averaged depth (render.msaaDepth=average) makes SSR halos.
Camera lampFromBelow() {
    Camera c;
    c.eye = {3.0f, 4.0f, 14.0f};
    c.target = {5.0f, 7.0f, 10.0f};
    return c;
}

struct DepthImage {
    std::vector<float> depth; // window depth, GL row order
};

DepthImage renderDepth(const Settings& s, const char* target) {
    auto session = testSession(wetRoadScene());
    std::map<std::string, std::vector<float>> readback{{target, {}}};
    session->draw({lampFromBelow(), sharedContext().target(), &s.options(), {}, &readback});
    DepthImage out;
    const std::vector<float>& rgba = readback[target];
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        out.depth.push_back(rgba[i]);
    }
    return out;
}

// Pixels whose resolved depth matches no real surface nearby.
int phantomDepths(const std::string& mode, int* silhouettePixels) {
    sharedContext().resize(kWidth, kHeight);
    const Camera cam = lampFromBelow();
    const glm::mat4 invProj = glm::inverse(cam.projection(float(kWidth) / float(kHeight)));
    auto distance = [&](float d) {
        glm::vec4 v = invProj * glm::vec4(0.0f, 0.0f, d * 2.0f - 1.0f, 1.0f);
        return -v.z / v.w;
    };
    Settings single;
    const DepthImage truth = renderDepth(single, "depth");
    Settings msaa;
    msaa.set("render.msaa", "4");
    msaa.set("render.msaaDepth", mode);
    const DepthImage resolved = renderDepth(msaa, "resolved depth");
    EXPECT_EQ(truth.depth.size(), std::size_t(kWidth * kHeight));
    EXPECT_EQ(resolved.depth.size(), truth.depth.size());
    if (resolved.depth.size() != truth.depth.size()) {
        return -1;
    }
    int phantoms = 0;
    *silhouettePixels = 0;
    for (int y = 1; y + 1 < kHeight; ++y) {
        for (int x = 1; x + 1 < kWidth; ++x) {
            const float r = resolved.depth[std::size_t(y) * kWidth + x];
            bool sky = false;
            bool object = false;
            bool real = r >= 1.0f;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const float t = truth.depth[std::size_t(y + dy) * kWidth + x + dx];
                    sky = sky || t >= 1.0f;
                    object = object || t < 1.0f;
                    real = real || (t < 1.0f && r < 1.0f &&
                                    std::abs(distance(r) - distance(t)) < 0.02f * distance(t));
                }
            }
            if (sky && object) { // the lamp's silhouette against the sky
                ++*silhouettePixels;
                phantoms += real ? 0 : 1;
            }
        }
    }
    return phantoms;
}

TEST_F(MsaaResolve, ClosestSampleDepthIsAlwaysARealSurface) {
    int silhouettes = 0;
    const int phantoms = phantomDepths("closest", &silhouettes);
    EXPECT_GT(silhouettes, 100);
    // A sample may catch a sub-pixel detail no pixel centre of the single-sample render shows
    // (a distant pole): a few such pixels are real surfaces the check cannot see.
    EXPECT_LE(phantoms, silhouettes / 100) << "of " << silhouettes << " silhouette pixels";
}

TEST_F(MsaaResolve, SampleZeroDepthIsAlwaysARealSurface) {
    int silhouettes = 0;
    const int phantoms = phantomDepths("sample0", &silhouettes);
    EXPECT_LE(phantoms, silhouettes / 100) << "of " << silhouettes;
}

// The check above can fail: the averaged resolve (render.msaaDepth=average) puts depths where no
// surface is along the silhouettes.
TEST_F(MsaaResolve, AveragedDepthInventsSurfacesAlongSilhouettes) {
    int silhouettes = 0;
    const int phantoms = phantomDepths("average", &silhouettes);
    EXPECT_GT(phantoms, silhouettes / 4) << "of " << silhouettes << " silhouette pixels";
    EXPECT_GT(silhouettes, 100);
}

// The reflections themselves, on the road from the default camera: with MSAA 4x and the closest
// sample's depth, the rays hit where the single-sample render's rays hit, give or take a pixel
// of antialiased edge. A phantom hit is a pixel whose ray reports a hit where no pixel within
// one of it does in the single-sample render (a reflection of a surface hanging in the air: the
// halo); a lost hit the other way round.
struct HitChanges {
    int phantom = 0;
    int lost = 0;
    int hits = 0; // single-sample pixels with a hit
};

std::vector<float> reflectionConfidence(const Settings& s) {
    auto session = testSession(wetRoadScene());
    std::map<std::string, std::vector<float>> readback{{"ssr reflection", {}}};
    FrameView view = defaultView(*session, s);
    view.readback = &readback;
    session->draw(view);
    std::vector<float> confidence;
    const std::vector<float>& rgba = readback["ssr reflection"];
    for (std::size_t i = 3; i < rgba.size(); i += 4) {
        confidence.push_back(rgba[i]);
    }
    return confidence;
}

HitChanges reflectionHitChanges(const std::string& depthMode) {
    // At 960x540: at smaller sizes more of the road reflects objects thinner than a pixel, whose
    // hits a pixel's samples see and its centre does not.
    constexpr int w = 960;
    constexpr int h = 540;
    sharedContext().resize(w, h);
    Settings single;
    single.set("ssr.resolution", "full"); // one ray per pixel: no resolve between them
    Settings msaa = single;
    msaa.set("render.msaa", "4");
    msaa.set("render.msaaDepth", depthMode);
    const std::vector<float> truth = reflectionConfidence(single);
    const std::vector<float> test = reflectionConfidence(msaa);
    HitChanges c;
    EXPECT_EQ(truth.size(), std::size_t(w * h));
    EXPECT_EQ(test.size(), truth.size());
    if (test.size() != truth.size() || truth.size() != std::size_t(w * h)) {
        return c;
    }
    auto hitNear = [&](const std::vector<float>& img, int x, int y) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (img[std::size_t(y + dy) * w + std::size_t(x + dx)] > 0.0f) {
                    return true;
                }
            }
        }
        return false;
    };
    for (int y = 1; y + 1 < h; ++y) {
        for (int x = 1; x + 1 < w; ++x) {
            const std::size_t i = std::size_t(y) * w + std::size_t(x);
            c.hits += truth[i] > 0.0f;
            c.phantom += test[i] > 0.0f && !hitNear(truth, x, y);
            c.lost += truth[i] > 0.0f && !hitNear(test, x, y);
        }
    }
    return c;
}

TEST_F(MsaaResolve, ClosestSampleReflectionsHaveNoHalos) {
    const HitChanges c = reflectionHitChanges("closest");
    // Measured: 26 phantom and 5 lost of 33,394 hits, at the sub-pixel poles and far cars.
    EXPECT_GT(c.hits, 20000);
    EXPECT_LE(c.phantom, c.hits / 500) << "of " << c.hits << " hits";
    EXPECT_LE(c.lost, c.hits / 500) << "of " << c.hits << " hits";
}

// The check above can fail: averaged depths along silhouettes are surfaces the rays hit.
TEST_F(MsaaResolve, AveragedDepthReflectionsGrowHalos) {
    const HitChanges closest = reflectionHitChanges("closest");
    const HitChanges averaged = reflectionHitChanges("average");
    // Measured: 159 phantom hits, rings around the lamp heads' reflections, against 26.
    EXPECT_GT(averaged.phantom, 3 * std::max(closest.phantom, 1))
        << "closest " << closest.phantom << ", average " << averaged.phantom << " of "
        << averaged.hits << " hits";
}

} // namespace
} // namespace cliphud::test
