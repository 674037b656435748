// drawHud: the HUD as ImGui draw-list geometry, built on the CPU (ImGui context and font atlas,
// no backend, no GL).

#include "app/hud/hud_draw.h"
#include "app/hud/hud_settings.h"
#include "render/settings.h"
#include "tests/support/hud_camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstring>
#include <string>

namespace cliphud::test {
namespace {

const glm::vec3 kEye(0.0f, 1.5f, 0.0f);

HudCamera camera() {
    return forwardCamera(kEye);
}

TrackedObject object(const std::string& label, glm::vec3 position, glm::vec4 colour,
                     int priority = 0) {
    TrackedObject o;
    o.id = label;
    o.label = label;
    o.position = position;
    o.colour = colour;
    o.priority = priority;
    return o;
}

// One ImGui frame around each test: the HUD goes into the foreground draw list.
class HudDraw : public ::testing::Test {
protected:
    void SetUp() override {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(1280, 720);
        io.DeltaTime = 1.0f / 60.0f;
        io.IniFilename = nullptr; // no imgui.ini left behind
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // builds the atlas on the CPU
    }
    void TearDown() override {
        if (inFrame) {
            ImGui::EndFrame();
        }
        ImGui::DestroyContext();
    }
    void end() {
        ImGui::EndFrame();
        inFrame = false;
    }
    ImDrawList& begin(bool vertexOffsets = true) {
        ImGuiIO& io = ImGui::GetIO();
        if (vertexOffsets) {
            io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
        } else {
            io.BackendFlags &= ~ImGuiBackendFlags_RendererHasVtxOffset;
        }
        ImGui::NewFrame();
        inFrame = true;
        ImDrawList& list = *ImGui::GetForegroundDrawList();
        base = list.VtxBuffer.Size;
        return list;
    }
    // Bounding box of the vertices added since begin().
    void bounds(const ImDrawList& list, ImVec2& lo, ImVec2& hi) const {
        lo = ImVec2(1e30f, 1e30f);
        hi = ImVec2(-1e30f, -1e30f);
        for (int i = base; i < list.VtxBuffer.Size; ++i) {
            const ImVec2 p = list.VtxBuffer[i].pos;
            lo = ImVec2(std::min(lo.x, p.x), std::min(lo.y, p.y));
            hi = ImVec2(std::max(hi.x, p.x), std::max(hi.y, p.y));
        }
    }
    int base = 0;
    bool inFrame = false;
};

TEST(HudText, FormatsDistancesLikeAGame) {
    const struct {
        float metres;
        const char* text;
    } cases[] = {{0.04f, "0.0 m"},      {4.24f, "4.2 m"},      {9.96f, "10 m"},
                 {48.4f, "48 m"},       {999.4f, "999 m"},     {999.6f, "1.0 km"},
                 {12345.0f, "12.3 km"}, {250000.0f, "250 km"}, {-1.0f, "? m"}};
    for (const auto& c : cases) {
        char buf[16];
        const std::size_t n = formatDistance(c.metres, buf);
        EXPECT_EQ(std::string(buf, n), c.text) << c.metres;
    }
}

TEST(HudText, ConvertsLinearColourToSrgb) {
    EXPECT_EQ(linearToSrgb8(0.0f), 0);
    EXPECT_EQ(linearToSrgb8(1.0f), 255);
    EXPECT_EQ(linearToSrgb8(2.0f), 255);
    EXPECT_EQ(linearToSrgb8(-1.0f), 0);
    EXPECT_NEAR(linearToSrgb8(0.2140f), 128, 1); // sRGB mid grey
    EXPECT_NEAR(linearToSrgb8(0.5f), 188, 1);
}

TEST_F(HudDraw, LabelAddsItsBoxAndFourVerticesPerVisibleGlyph) {
    const std::vector<TrackedObject> objects = {
        object("Car 12", kEye + glm::vec3(0, 0, -48), glm::vec4(1, 0, 0, 1))};
    MarkerLayoutOptions options;
    MarkerLayout layout;
    options.labels = false;
    layout.update(objects, camera(), options);
    ImDrawList& list = begin();
    HudDrawCounts counts = drawHud(list, objects, layout, HudStyle{});
    const int ringOnly = list.VtxBuffer.Size - base;
    EXPECT_EQ(counts.markers, 1u);
    EXPECT_EQ(counts.labels, 0u);
    EXPECT_GT(ringOnly, 16); // two 16-segment rings
    options.labels = true;
    layout.update(objects, camera(), options);
    const int before = list.VtxBuffer.Size;
    counts = drawHud(list, objects, layout, HudStyle{});
    EXPECT_EQ(counts.labels, 1u);
    // "Car 12  48 m": C a r 1 2 4 8 m are visible glyphs, spaces are not; plus the 4-vertex box.
    EXPECT_EQ(list.VtxBuffer.Size - before - ringOnly, 8 * 4 + 4);
}

TEST_F(HudDraw, RingSurroundsTheMarkerInTheObjectsColour) {
    const std::vector<TrackedObject> objects = {
        object("w", kEye + glm::vec3(0, 0, -20), glm::vec4(0, 1, 0, 1))};
    MarkerLayoutOptions options;
    options.labels = false;
    MarkerLayout layout;
    const PlacedMarker m = layout.update(objects, camera(), options)[0];
    ImDrawList& list = begin();
    HudStyle style;
    drawHud(list, objects, layout, style);
    ImVec2 lo, hi;
    bounds(list, lo, hi);
    const float reach = style.markerSize + 0.5f * (style.thickness + 2.0f) + 1.5f; // + AA fringe
    EXPECT_NEAR(lo.x, m.screen.x - reach, 1.5f);
    EXPECT_NEAR(hi.x, m.screen.x + reach, 1.5f);
    EXPECT_NEAR(lo.y, m.screen.y - reach, 1.5f);
    EXPECT_NEAR(hi.y, m.screen.y + reach, 1.5f);
    const ImU32 green = IM_COL32(0, 255, 0, 255);
    EXPECT_TRUE(std::any_of(list.VtxBuffer.begin() + base, list.VtxBuffer.end(),
                            [&](const ImDrawVert& v) { return v.col == green; }));
}

TEST_F(HudDraw, ArrowTipSitsOnTheBorderPointingAtTheTarget) {
    // Behind-left: arrow on the left edge at mid height, pointing left.
    const std::vector<TrackedObject> objects = {
        object("hazard", kEye + glm::vec3(-10, 0, 5), glm::vec4(1, 0.5f, 0, 1))};
    MarkerLayoutOptions options;
    options.labels = false;
    MarkerLayout layout;
    const PlacedMarker m = layout.update(objects, camera(), options)[0];
    ASSERT_EQ(m.edge, BorderEdge::Left);
    ImDrawList& list = begin();
    HudStyle style;
    const HudDrawCounts counts = drawHud(list, objects, layout, style);
    EXPECT_EQ(counts.arrows, 1u);
    ImVec2 lo, hi;
    bounds(list, lo, hi);
    EXPECT_NEAR(lo.x, 0.0f, 4.0f); // the outline's mitre at the sharp tip
    EXPECT_NEAR(hi.x, style.arrowSize, 2.5f);
    EXPECT_NEAR(lo.y, 360.0f - 0.5f * style.arrowSize, 2.5f);
    EXPECT_NEAR(hi.y, 360.0f + 0.5f * style.arrowSize, 2.5f);
    // The leftmost vertex is the tip, at mid height.
    const auto tip = std::min_element(
        list.VtxBuffer.begin() + base, list.VtxBuffer.end(),
        [](const ImDrawVert& a, const ImDrawVert& b) { return a.pos.x < b.pos.x; });
    EXPECT_NEAR(tip->pos.y, 360.0f, 1.0f);
}

TEST_F(HudDraw, BestRankedMarkerIsDrawnLast) {
    const glm::vec4 red(1, 0, 0, 1), blue(0, 0, 1, 1);
    const std::vector<TrackedObject> objects = {
        object("important", kEye + glm::vec3(0, 0, -30), red, 5),
        object("other", kEye + glm::vec3(0, 0, -20), blue, 0)};
    MarkerLayoutOptions options;
    options.labels = false;
    MarkerLayout layout;
    layout.update(objects, camera(), options);
    ImDrawList& list = begin();
    drawHud(list, objects, layout, HudStyle{});
    EXPECT_EQ(list.VtxBuffer.back().col & ~IM_COL32_A_MASK, IM_COL32(255, 0, 0, 0));
}

TEST_F(HudDraw, OverlappingLabelsKeepTheBetterRankedOne) {
    // Three markers a few pixels apart: their labels would overlap; the nearest (best ranked)
    // keeps its label, and a fourth far away keeps its own.
    const std::vector<TrackedObject> objects = {
        object("far", kEye + glm::vec3(0.1f, 0, -42), glm::vec4(1, 0, 0, 1)),
        object("near", kEye + glm::vec3(0, 0, -40), glm::vec4(0, 1, 0, 1)),
        object("mid", kEye + glm::vec3(-0.1f, 0, -41), glm::vec4(0, 0, 1, 1)),
        object("apart", kEye + glm::vec3(8, 0, -40), glm::vec4(1, 1, 0, 1))};
    MarkerLayout layout;
    layout.update(objects, camera(), {});
    ImDrawList& list = begin();
    HudStyle style;
    HudDrawCounts counts = drawHud(list, objects, layout, style);
    EXPECT_EQ(counts.markers, 4u);
    EXPECT_EQ(counts.labels, 2u);
    EXPECT_EQ(counts.labelsHidden, 2u);
    // The label text drawn last among the three is the green one's (near), on top and alone.
    const auto greenText =
        std::count_if(list.VtxBuffer.begin() + base, list.VtxBuffer.end(),
                      [](const ImDrawVert& v) { return v.col == IM_COL32(0, 255, 0, 255); });
    const auto redText =
        std::count_if(list.VtxBuffer.begin() + base, list.VtxBuffer.end(),
                      [](const ImDrawVert& v) { return v.col == IM_COL32(255, 0, 0, 255); });
    EXPECT_GT(greenText, redText); // same ring, plus the label's glyphs
    style.declutterLabels = false;
    counts = drawHud(list, objects, layout, style);
    EXPECT_EQ(counts.labels, 4u);
    EXPECT_EQ(counts.labelsHidden, 0u);
}

TEST_F(HudDraw, FadedAndInvisibleMarkersCarryTheirAlpha) {
    std::vector<TrackedObject> objects = {
        object("far", kEye + glm::vec3(0, 0, -400), glm::vec4(1, 1, 1, 1))};
    MarkerLayoutOptions options;
    options.fadeStart = 100.0f;
    options.fadeEnd = 200.0f;
    options.fadeMinAlpha = 0.5f;
    MarkerLayout layout;
    layout.update(objects, camera(), options);
    ImDrawList& list = begin();
    drawHud(list, objects, layout, HudStyle{});
    for (int i = base; i < list.VtxBuffer.Size; ++i) {
        const unsigned alpha = (list.VtxBuffer[i].col >> IM_COL32_A_SHIFT) & 0xffu;
        EXPECT_LE(alpha, 128u); // at most half, AA fringes at zero
    }
    options.maxMarkers = 0;
    layout.update(objects, camera(), options);
    const int before = list.VtxBuffer.Size;
    drawHud(list, objects, layout, HudStyle{});
    EXPECT_EQ(list.VtxBuffer.Size, before);
}

TEST_F(HudDraw, StopsBeforeTheSixteenBitLimitWithoutVertexOffsets) {
    std::vector<TrackedObject> objects;
    for (int i = 0; i < 4000; ++i) {
        objects.push_back(
            object("object " + std::to_string(i),
                   kEye + glm::vec3(float(i % 40) - 20.0f, float(i / 40) * 0.1f - 5.0f, -40.0f),
                   glm::vec4(1)));
    }
    MarkerLayoutOptions options;
    options.maxMarkers = 100000;
    MarkerLayout layout;
    layout.update(objects, camera(), options);
    ASSERT_EQ(layout.visibleOrder().size(), objects.size());
    {
        ImDrawList& list = begin(false);
        const HudDrawCounts counts = drawHud(list, objects, layout, HudStyle{});
        EXPECT_TRUE(counts.truncated);
        EXPECT_LT(counts.markers, objects.size());
        EXPECT_LE(list._VtxCurrentIdx, 65535u);
        end();
    }
    ImDrawList& list = begin(true);
    const HudDrawCounts counts = drawHud(list, objects, layout, HudStyle{});
    EXPECT_FALSE(counts.truncated);
    EXPECT_EQ(counts.markers, objects.size());
    EXPECT_GT(list.VtxBuffer.Size, 65535);
}

TEST(HudSettings, OverlaySettingsReachTheLayoutAndTheStyle) {
    Settings s;
    s.set("overlay.occlusion", "hide");
    s.set("overlay.safeMargin", "40");
    s.set("overlay.maxMarkers", "7");
    s.set("overlay.arrows", "false");
    s.set("overlay.arrowSize", "30");
    s.set("overlay.textScale", "2");
    s.set("overlay.declutter", "off");
    const MarkerLayoutOptions o = markerLayoutOptions(s.options().overlay);
    EXPECT_EQ(o.occlusion, OcclusionMode::Hide);
    EXPECT_EQ(o.safeArea.left, 40.0f);
    EXPECT_EQ(o.safeArea.bottom, 40.0f);
    EXPECT_EQ(o.maxMarkers, 7);
    EXPECT_FALSE(o.arrows);
    EXPECT_EQ(o.arrowSize, 30.0f);
    EXPECT_EQ(o.labelHeight, 2.0f * 13.0f + 2.0f * kLabelPadding + 1.0f); // textScale 2
    const HudStyle style = hudStyle(s.options().overlay);
    EXPECT_EQ(style.arrowSize, 30.0f);
    EXPECT_EQ(style.textScale, 2.0f);
    EXPECT_FALSE(style.declutterLabels);
    EXPECT_EQ(markerLayoutOptions(OverlayOptions{}).occlusion, OcclusionMode::Dim);
}

} // namespace
} // namespace cliphud::test
