// The tracked-object sources on the CPU: parsing feed lines (what bounds how many updates per
// second the reader thread keeps up with), applying them to the registry, and the per-frame
// node following for 10^3 to 10^5 objects, and the frame's apply step of a live feed of 1,000
// timed objects at 100 Hz (issue 17: at most 1 ms of CPU a frame).

#include "app/tracking/feed_line.h"
#include "app/tracking/tracked_objects.h"
#include "render/scene/scene.h"
#include "tests/support/live_feed_loop.h"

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

// One 60 Hz frame of a live feed of n timed objects at 100 Hz (positions and velocities): the
// n * 100 / 60 updates that arrived since the last frame (1,667 for 1,000 objects) taken from
// the queue, through the clock offset into the registry, then every object sampled at
// now - delay. The queue is filled outside the timing (the reader thread does that); the items
// carry an origin text as the reader's do. Two seconds of feed first, so every object's track
// is as long as it gets.
void BM_LiveFeedFrame_100Hz(benchmark::State& state) {
    const int n = int(state.range(0));
    constexpr double kOrigin = 1765000000.0;
    constexpr double kRate = 100.0, kFps = 60.0;
    Scene scene;
    test::LiveFeedLoop loop(scene);
    std::vector<std::string> ids;
    for (int i = 0; i < n; ++i) {
        ids.push_back("vehicle " + std::to_string(i));
    }
    long long next = 0; // the next update to send: sample next / n of object next % n
    long long frame = 0;
    std::size_t line = 0;
    auto fill = [&](double now) {
        for (;; ++next) {
            const long long k = next / n;
            const int i = int(next % n);
            const double t = k / kRate;
            const double arrival = t + 0.002;
            if (arrival > now) {
                break;
            }
            FeedItem item;
            item.update.id = ids[std::size_t(i)];
            item.update.time = kOrigin + t;
            const float x = float(i % 40) * 3.5f, z = -float(i / 40) * 8.0f - 20.0f * float(t);
            item.update.position = glm::vec3(x, 0.0f, z);
            item.update.velocity = glm::vec3(0.0f, 0.0f, -20.0f);
            item.origin = "feed udp:9000 line " + std::to_string(++line);
            item.arrival = arrival;
            loop.queue().push(std::move(item));
        }
    };
    const TrackingOptions options = kTrackingDefaults;
    for (; frame < 120; ++frame) {
        fill(frame / kFps);
        loop.update(scene, frame / kFps, options);
    }
    std::size_t applied = loop.applied();
    for (auto _ : state) {
        state.PauseTiming();
        fill(frame / kFps);
        state.ResumeTiming();
        benchmark::DoNotOptimize(loop.update(scene, frame / kFps, options).data());
        ++frame;
    }
    if (loop.applied() != loop.taken() || loop.registry().objects().size() != std::size_t(n)) {
        state.SkipWithError("updates were not applied");
    }
    state.counters["updates/frame"] =
        benchmark::Counter(double(loop.applied() - applied) / double(state.iterations()));
}
BENCHMARK(BM_LiveFeedFrame_100Hz)->Arg(1000)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace cliphud

BENCHMARK_MAIN();
