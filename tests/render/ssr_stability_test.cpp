// Hard cameras for screen-space reflections: every method, a few frames each, with the HDR
// targets read back as floats and scanned. No NaN or Inf may appear in the traced reflection or
// in the composited colour (the composite and the tone mapper both hide NaN from the screen, so
// the 8-bit picture alone would prove nothing).

#include "render/renderer.h"
#include "render/scene/road_scenes.h"
#include "tests/support/gl_test.h"

#include <cmath>

namespace cliphud::test {
namespace {

struct HardCamera {
    const char* name;
    Camera camera;
    int width;
    int height;
};

std::vector<HardCamera> hardCameras() {
    auto cam = [](glm::vec3 eye, glm::vec3 target, glm::vec3 up = {0, 1, 0}) {
        Camera c;
        c.eye = eye;
        c.target = target;
        c.up = up;
        return c;
    };
    std::vector<HardCamera> cams;
    cams.push_back({"straight down (rays return to the eye)",
                    cam({1, 20, -10}, {1, 0, -10}, {0, 0, -1}), 48, 27});
    cams.push_back(
        {"grazing, 2 cm above the road", cam({1.9f, 0.02f, 10}, {1.9f, 0.0f, -200}), 48, 27});
    cams.push_back({"steep, rays toward the camera", cam({0, 4, 0}, {0, 0, -1.5f}), 48, 27});
    cams.push_back({"below the road plane", cam({0, -2, 10}, {0, -2, -50}), 48, 27});
    Camera tiny = cam({1.9f, 1.5f, 6}, {1, 0.5f, -60});
    tiny.zNear = 1e-4f;
    tiny.zFar = 1e6f;
    cams.push_back({"near 1e-4, far 1e6", tiny, 48, 27});
    Camera infinite = cam({1.9f, 1.5f, 6}, {1, 0.5f, -60});
    infinite.zFar = 0.0f;
    cams.push_back({"infinite far plane", infinite, 48, 27});
    cams.push_back({"1x1 viewport", cam({1.9f, 1.5f, 6}, {1, 0.5f, -60}), 1, 1});
    return cams;
}

class SsrStability : public GlTest {};

TEST_F(SsrStability, NoNaNOrInfInAnyFrameOfTheSweep) {
    const char* variants[][2] = {
        {"ssr.method", "linear"},   {"ssr.method", "refine"},   {"ssr.method", "dda"},
        {"ssr.method", "hiz"},      {"ssr.method", "planar"},   {"render.msaa", "4"},
        {"ssr.resolution", "half"}, {"ssr.source", "previous"}, {"ssr.debug", "difference"},
        {"ssr.stage", "fragment"},
    };
    int scanned = 0;
    for (const HardCamera& hc : hardCameras()) {
        sharedContext().resize(hc.width, hc.height);
        for (const auto& v : variants) {
            Settings s;
            s.set(v[0], v[1]);
            auto session = testSession(wetRoadScene());
            std::map<std::string, std::vector<float>> readback{{"hdr + reflections", {}},
                                                               {"ssr reflection", {}}};
            for (int frame = 0; frame < 3; ++frame) {
                FrameView view{hc.camera, sharedContext().target(), &s.options(), {}, &readback};
                view.camera.eye.x += 0.05f * float(frame); // a moving camera for source=previous
                session->draw(view);
                for (const auto& [name, data] : readback) {
                    for (std::size_t i = 0; i < data.size(); ++i) {
                        ASSERT_TRUE(std::isfinite(data[i]))
                            << hc.name << ", " << v[0] << "=" << v[1] << ", frame " << frame << ": "
                            << name << " value " << i << " is " << data[i];
                    }
                    scanned += (name == "hdr + reflections" && !data.empty()) ? 1 : 0;
                }
            }
        }
    }
    // The composite ran for every camera and variant (SSR is on for the road in all of them).
    EXPECT_EQ(scanned, int(hardCameras().size()) * 10 * 3);
}

} // namespace
} // namespace cliphud::test
