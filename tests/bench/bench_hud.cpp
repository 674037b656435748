// One HUD frame on the CPU for 1,000 / 10,000 / 100,000 tracked objects: the batch projection,
// hysteresis, ranking and border stacking (MarkerLayout::update), then the ImGui draw-list
// geometry (drawHud). The goal: at most 1 ms per frame for 10,000 objects.
//
// Cases: layout only; layout + drawing with the default settings (overlay.maxMarkers = 256,
// safe margin 24 px); and the same with every marker drawn (maxMarkers unlimited), the worst
// case. The camera turns a little every frame, as in the viewer, so the hysteresis works.
// Run by hand, e.g.
//   bench_hud --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The CTest smoke test runs only the 1,000-object cases for a millisecond each.

#include "app/hud/hud_draw.h"
#include "app/hud/hud_settings.h"
#include "overlay/marker_layout.h"

#include <benchmark/benchmark.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace cliphud {
namespace {

const glm::vec3 kEye(0.0f, 1.5f, 0.0f);
constexpr Viewport kViewport{0, 0, 1920, 1080};

HudCamera camera(float yawDegrees) {
    const float yaw = glm::radians(yawDegrees);
    const glm::vec3 forward(-std::sin(yaw), -0.05f, -std::cos(yaw));
    HudCamera c;
    c.viewProj = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 2000.0f) *
                 glm::lookAt(kEye, kEye + forward, glm::vec3(0, 1, 0));
    c.eye = kEye;
    c.viewport = kViewport;
    return c;
}

// Objects on all sides within 5 to 400 m: about a quarter in view, the rest off screen or
// behind; a third with bounds (vehicles); priorities 0 to 3; fixed seed.
std::vector<TrackedObject> world(std::size_t n) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<TrackedObject> objects(n);
    for (std::size_t i = 0; i < n; ++i) {
        TrackedObject& o = objects[i];
        o.id = "obj-" + std::to_string(i);
        o.label = (i % 3 == 0 ? "Car " : i % 3 == 1 ? "Waypoint " : "Hazard ") + std::to_string(i);
        o.priority = int(u(rng) * 4.0f);
        const float angle = u(rng) * 6.2831853f;
        const float distance = 5.0f + 395.0f * u(rng);
        o.position = kEye + glm::vec3(distance * std::sin(angle), 20.0f * (u(rng) - 0.5f),
                                      -distance * std::cos(angle));
        o.colour = glm::vec4(u(rng), u(rng), u(rng), 1.0f);
        if (i % 3 == 0) {
            o.halfExtent = glm::vec3(0.9f, 0.75f, 2.2f);
        }
    }
    return objects;
}

// An ImGui context with its font atlas built on the CPU: no backend, no GL.
struct ImGuiCpu {
    ImGuiCpu() {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(kViewport.width, kViewport.height);
        io.DeltaTime = 1.0f / 60.0f;
        io.IniFilename = nullptr; // no imgui.ini left behind
        io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
        ImGui::NewFrame(); // sets the shared draw data (font, white pixel) our list uses
    }
    ~ImGuiCpu() {
        ImGui::EndFrame();
        ImGui::DestroyContext();
    }
};

enum class Work { Layout, Frame, FrameAllDrawn };

void run(benchmark::State& state, Work work) {
    const std::vector<TrackedObject> objects = world(std::size_t(state.range(0)));
    ImGuiCpu imgui;
    ImDrawList list(ImGui::GetDrawListSharedData());
    HudStyle style = hudStyle(OverlayOptions{});
    style.font = ImGui::GetIO().Fonts->Fonts[0];
    MarkerLayoutOptions options = markerLayoutOptions(OverlayOptions{});
    if (work == Work::FrameAllDrawn) {
        options.maxMarkers = int(objects.size());
    }
    MarkerLayout layout;
    int frame = 0;
    std::size_t visible = 0, vertices = 0;
    const auto oneFrame = [&] {
        const float yaw = 2.0f * std::sin(0.01f * float(frame++)); // a slow look left and right
        layout.update(objects, camera(yaw), options);
        if (work != Work::Layout) {
            list._ResetForNewFrame();
            list.Flags |= ImDrawListFlags_AllowVtxOffset;
            list.PushTextureID(ImGui::GetIO().Fonts->TexID);
            list.PushClipRect(ImVec2(0, 0), ImVec2(kViewport.width, kViewport.height));
            drawHud(list, objects, layout, style);
            vertices = std::size_t(list.VtxBuffer.Size);
        }
        visible = layout.visibleOrder().size();
    };
    // One frame untimed, as in the viewer, where buffers keep their capacity from frame to
    // frame: the first frame's allocations and page faults are not a per-frame cost.
    oneFrame();
    for (auto _ : state) {
        oneFrame();
        benchmark::DoNotOptimize(layout.markers().data());
        benchmark::ClobberMemory();
    }
    state.counters["visible"] = double(visible);
    state.counters["vertices"] = double(vertices);
    state.counters["per_object"] =
        benchmark::Counter(double(objects.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
}

void BM_HudLayout(benchmark::State& state) {
    run(state, Work::Layout);
}
void BM_HudFrame(benchmark::State& state) {
    run(state, Work::Frame);
}
void BM_HudFrameAllDrawn(benchmark::State& state) {
    run(state, Work::FrameAllDrawn);
}

BENCHMARK(BM_HudLayout)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HudFrame)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HudFrameAllDrawn)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace cliphud

BENCHMARK_MAIN();
