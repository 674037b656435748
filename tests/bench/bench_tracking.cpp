// The tracked-object sources on the CPU: parsing feed lines (what bounds how many updates per
// second the reader thread keeps up with), applying them to the registry, and the per-frame
// node following for 10^3 to 10^5 objects.

#include "app/tracking/feed_line.h"
#include "app/tracking/tracked_objects.h"
#include "render/scene/scene.h"

#include <benchmark/benchmark.h>

#include <string>

namespace cliphud {
namespace {

void BM_ParseFeedLine_Position(benchmark::State& state) {
    const std::string line = R"({"id": "car 1234", "position": [12.25, 0.5, -340.125]})";
    for (auto _ : state) {
        FeedLine l = parseFeedLine(line);
        benchmark::DoNotOptimize(l);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseFeedLine_Position);

void BM_ParseFeedLine_Create(benchmark::State& state) {
    const std::string line =
        R"({"id": "car 1234", "label": "Car 1234", "kind": "vehicle", "priority": 2, )"
        R"("colour": [1, 0.5, 0.2, 1], "position": [12.25, 0.5, -340.125], )"
        R"("halfExtent": [0.9, 0.7, 2.2]})";
    for (auto _ : state) {
        FeedLine l = parseFeedLine(line);
        benchmark::DoNotOptimize(l);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseFeedLine_Create);

// A scene of n nodes with a box mesh each, every one tracked, so frame() follows n nodes.
Scene boxes(int n) {
    Scene s;
    Mesh box;
    box.primitives.emplace_back();
    box.primitives[0].bounds.add(glm::vec3(-1.0f));
    box.primitives[0].bounds.add(glm::vec3(1.0f));
    s.meshes.push_back(box);
    for (int i = 0; i < n; ++i) {
        Node node;
        node.name = "box " + std::to_string(i);
        node.mesh = 0;
        node.translation = glm::vec3(float(i % 100), 0.0f, -float(i / 100));
        node.track = TrackInfo{};
        s.nodes.push_back(node);
    }
    s.updateWorldTransforms();
    return s;
}

void BM_RegistryFrame_NodeFollowers(benchmark::State& state) {
    Scene scene = boxes(int(state.range(0)));
    TrackedObjects registry;
    registry.reset(scene, {});
    for (auto _ : state) {
        benchmark::DoNotOptimize(registry.frame(scene).data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RegistryFrame_NodeFollowers)->Arg(1000)->Arg(10000)->Arg(100000);

void BM_RegistryApply_Position(benchmark::State& state) {
    Scene scene;
    TrackedObjects registry;
    registry.reset(scene, {});
    const int n = int(state.range(0));
    std::vector<TrackUpdate> updates(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        updates[std::size_t(i)].id = "car " + std::to_string(i);
        updates[std::size_t(i)].position = glm::vec3(float(i), 0.0f, 0.0f);
        registry.apply(scene, updates[std::size_t(i)]);
    }
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(registry.apply(scene, updates[i]));
        i = i + 1 == updates.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RegistryApply_Position)->Arg(10000);

} // namespace
} // namespace cliphud

BENCHMARK_MAIN();
