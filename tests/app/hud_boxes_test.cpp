// drawHud with oriented boxes and stale objects, built on the CPU (ImGui context and font
// atlas, no backend, no GL): a stale marker's vertices carry the staleAlpha-dimmed alpha, and a
// truck whose centre is beside the camera is drawn as a bracket at the screen edge, not an
// arrow; overlay.staleAlpha reaches the layout.

#include "app/hud/hud_draw.h"
#include "app/hud/hud_settings.h"
#include "render/settings.h"
#include "tests/support/hud_camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

const glm::vec3 kEye(0.0f, 1.2f, 0.0f);

HudCamera camera() {
    return forwardCamera(kEye);
}

TrackedObject truck(glm::vec3 position, bool stale = false) {
    TrackedObject o;
    o.id = "truck";
    o.position = position;
    o.halfExtent = glm::vec3(0.95f, 0.8f, 2.25f);
    o.orientation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 1, 0));
    o.colour = glm::vec4(1.0f, 0.5f, 0.0f, 1.0f);
    o.stale = stale;
    return o;
}

class HudBoxes : public ::testing::Test {
protected:
    void SetUp() override {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(1280, 720);
        io.DeltaTime = 1.0f / 60.0f;
        io.IniFilename = nullptr;
        io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        ImGui::NewFrame();
    }
    void TearDown() override {
        ImGui::EndFrame();
        ImGui::DestroyContext();
    }

    // Draws one object into a fresh list; the largest vertex alpha and the vertices' x range.
    struct Drawn {
        HudDrawCounts counts;
        unsigned maxAlpha = 0;
        float x0 = 1e30f, x1 = -1e30f;
    };
    Drawn draw(const TrackedObject& o, const MarkerLayoutOptions& options) {
        MarkerLayout layout;
        const std::vector<TrackedObject> objects = {o};
        layout.update(objects, camera(), options);
        ImDrawList list(ImGui::GetDrawListSharedData());
        list._ResetForNewFrame();
        list.PushTextureID(ImGui::GetIO().Fonts->TexID);
        list.PushClipRect(ImVec2(0, 0), ImVec2(1280, 720));
        Drawn d;
        HudStyle style;
        style.font = ImGui::GetIO().Fonts->Fonts[0];
        d.counts = drawHud(list, objects, layout, style);
        for (const ImDrawVert& v : list.VtxBuffer) {
            d.maxAlpha = std::max(d.maxAlpha, unsigned(v.col >> IM_COL32_A_SHIFT) & 0xffu);
            d.x0 = std::min(d.x0, v.pos.x);
            d.x1 = std::max(d.x1, v.pos.x);
        }
        return d;
    }
};

TEST_F(HudBoxes, StaleMarkerIsDrawnDimmedByStaleAlpha) {
    MarkerLayoutOptions options;
    options.labels = false;
    options.staleAlpha = 0.4f;
    const Drawn fresh = draw(truck(glm::vec3(0, 1, -20)), options);
    const Drawn stale = draw(truck(glm::vec3(0, 1, -20), true), options);
    ASSERT_EQ(fresh.counts.markers, 1u);
    ASSERT_EQ(stale.counts.markers, 1u);
    EXPECT_EQ(fresh.maxAlpha, 255u);
    EXPECT_EQ(stale.maxAlpha, unsigned(0.4f * 255.0f + 0.5f));
}

TEST_F(HudBoxes, TruckBesideTheCameraIsABracketAtTheRightEdge) {
    MarkerLayoutOptions options;
    options.labels = false;
    const Drawn d = draw(truck(glm::vec3(2.5f, 0.8f, -0.5f)), options);
    EXPECT_EQ(d.counts.markers, 1u);
    EXPECT_EQ(d.counts.arrows, 0u);
    // The bracket's right legs on the edge, drawn whole: pulled in by half the outline width
    // and the anti-aliasing fringe.
    EXPECT_GT(d.x1, 1279.0f);
    EXPECT_LE(d.x1, 1280.0f + 1e-3f);
    EXPECT_GT(d.x0, 640.0f); // all of it on the right half
}

TEST(HudBoxesSettings, StaleAlphaSettingReachesTheLayout) {
    Settings s;
    EXPECT_EQ(markerLayoutOptions(s.options().overlay).staleAlpha, 0.4f);
    s.set("overlay.staleAlpha", "0.25");
    EXPECT_EQ(markerLayoutOptions(s.options().overlay).staleAlpha, 0.25f);
}

} // namespace
} // namespace cliphud::test
