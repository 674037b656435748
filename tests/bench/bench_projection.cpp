// Throughput of the seed, a glm::project loop, projectAndClip and projectAndClipBatch, in cache
// (4096 points) and out of cache (16M points), beside the memory bandwidth of the same run; and
// what large-world accuracy costs (float, camera-relative float, double), with the worst pixel
// error against a long double reference as a counter.
//
// Every case reports items_per_second (points/s) and per_point (seconds per point). Run by hand,
// e.g.
//   bench_projection --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The CTest smoke test runs only the 4096-point cases for a millisecond each.

#include "../overlay/reference.h"

#include "overlay/camera_relative.h"
#include "overlay/projection.h"
#include "overlay/projection_batch.h"
#include "overlay/projection_double.h"
#include "overlay/projection_baseline.h"

#include <benchmark/benchmark.h>

#include <immintrin.h>

#include <glm/ext/matrix_projection.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace cliphud {
namespace {

constexpr std::int64_t kInCache = 4096;
constexpr std::int64_t kOutOfCache = 16 << 20;
constexpr Viewport kViewport{0, 0, 1920, 1080};
// Logical bytes per point of the batch kernel: packed vec3 in, 5 floats and a flag byte out.
constexpr double kBatchBytesPerPoint = 12 + 5 * 4 + 1;

struct Camera {
    glm::mat4 view, projection, viewProj;
};

Camera camera() {
    Camera c;
    c.view = glm::lookAt(glm::vec3(3, 2, 10), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    c.projection = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 1000.0f);
    c.viewProj = c.projection * c.view;
    return c;
}

// About 65% visible, 20% outside in front, 15% behind the camera; fixed seed.
std::vector<glm::vec3> scenePoints(std::size_t n) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const glm::mat4 toWorld = glm::inverse(camera().view);
    std::vector<glm::vec3> points(n);
    for (std::size_t i = 0; i < n; ++i) {
        const float kind = 0.5f * (u(rng) + 1.0f);
        const float depth = 1.0f + 99.0f * 0.5f * (u(rng) + 1.0f);
        glm::vec3 eye;
        if (kind < 0.65f) {
            eye = {0.9f * u(rng) * depth * 1.02f, 0.9f * u(rng) * depth * 0.57f, -depth};
        } else if (kind < 0.85f) {
            eye = {3.0f * u(rng) * depth, 3.0f * u(rng) * depth, -depth};
        } else {
            eye = {u(rng) * depth, u(rng) * depth, depth};
        }
        points[i] = glm::vec3(toWorld * glm::vec4(eye, 1.0f));
    }
    return points;
}

void setRates(benchmark::State& state, std::int64_t points) {
    state.SetItemsProcessed(state.iterations() * points);
    // Seconds per point: the console shows it with an SI prefix, e.g. "per_point=2.1ns".
    state.counters["per_point"] =
        benchmark::Counter(double(state.iterations()) * double(points),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// setRates, plus the bytes a batch moves per point (what the memory mixes move too), so the
// console shows the kernel's and the mixes' bandwidth side by side.
void setBatchRates(benchmark::State& state) {
    setRates(state, state.range(0));
    state.SetBytesProcessed(
        std::int64_t(double(state.iterations() * state.range(0)) * kBatchBytesPerPoint));
}

// The loop every per-point case times: `project` once per point of `in`, stored so the calls
// cannot be dropped. It is inlined, so each case measures its own call and nothing more.
template <typename In, typename Project>
auto timePerPoint(benchmark::State& state, const std::vector<In>& in, Project project) {
    const std::size_t n = in.size();
    std::vector<decltype(project(in[0]))> out(n);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            out[i] = project(in[i]);
        }
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    setRates(state, state.range(0));
    return out;
}

void BM_Baseline(benchmark::State& state) {
    const std::vector<glm::vec3> in = scenePoints(std::size_t(state.range(0)));
    const glm::mat4 viewProj = camera().viewProj;
    timePerPoint(state, in, [&](const glm::vec3& p) {
        return projectAndClipBaseline(p, viewProj, kViewport);
    });
}

// The usual glm call: view and projection passed separately, window coordinates out.
void BM_GlmProject(benchmark::State& state) {
    const std::vector<glm::vec3> in = scenePoints(std::size_t(state.range(0)));
    const Camera c = camera();
    const glm::vec4 viewport(kViewport.x, kViewport.y, kViewport.width, kViewport.height);
    timePerPoint(state, in, [&](const glm::vec3& p) {
        return glm::project(p, c.view, c.projection, viewport);
    });
}

void BM_ScalarRobust(benchmark::State& state) {
    const std::vector<glm::vec3> in = scenePoints(std::size_t(state.range(0)));
    const glm::mat4 viewProj = camera().viewProj;
    timePerPoint(state, in,
                 [&](const glm::vec3& p) { return projectAndClip(p, viewProj, kViewport); });
}

struct BatchStorage {
    explicit BatchStorage(std::size_t n) : sx(n), sy(n), dx(n), dy(n), depth(n), flags(n) {}
    ClipBatchOutput out() {
        return {sx.data(), sy.data(), dx.data(), dy.data(), depth.data(), flags.data()};
    }
    std::vector<float> sx, sy, dx, dy, depth;
    std::vector<std::uint8_t> flags;
};

// The loop every batch case times: `project(out)` fills the arrays once per iteration. Callers
// allocate their inputs before calling, so the arrays come after them on the heap: heap order
// sets each array's offset within a cache line, which the kernel's speed depends on.
template <typename Project> BatchStorage timeBatch(benchmark::State& state, Project project) {
    BatchStorage storage(std::size_t(state.range(0)));
    const ClipBatchOutput out = storage.out();
    for (auto _ : state) {
        project(out);
        benchmark::DoNotOptimize(out.screenX);
        benchmark::ClobberMemory();
    }
    return storage;
}

// Arg 0: points; arg 1 (optional): BatchIsa to force, capped at what this CPU supports.
void BM_Batch(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const BatchIsa isa = state.range(1) < 0 ? BatchIsa::Automatic : BatchIsa(state.range(1));
    state.SetLabel(isa == BatchIsa::Automatic ? "automatic" : "forced");
    state.counters["isa"] = double(int(batchIsa(isa)));
    const std::vector<glm::vec3> in = scenePoints(n);
    const glm::mat4 viewProj = camera().viewProj;
    timeBatch(state, [&](const ClipBatchOutput& out) {
        projectAndClipBatch(in.data(), n, viewProj, kViewport, {}, out, isa);
    });
    setBatchRates(state);
}

void BM_BatchSoA(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const std::vector<glm::vec3> in = scenePoints(n);
    std::vector<float> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = in[i].x, y[i] = in[i].y, z[i] = in[i].z;
    }
    const glm::mat4 viewProj = camera().viewProj;
    timeBatch(state, [&](const ClipBatchOutput& out) {
        projectAndClipBatch(x.data(), y.data(), z.data(), n, viewProj, kViewport, {}, out);
    });
    setRates(state, state.range(0));
}

// Memory bandwidth of this run, in the batch kernel's own mix: per point 12 bytes read (packed
// vec3) and 21 written (five floats and a flag byte), block by block, with next to no arithmetic
// (integer sums and plain vector stores, even for baseline x86-64). At 16M points the
// fastest of this, MemoryStreamsNonTemporal and MemoryStreamsFullLines is the floor for the batch
// kernel: bytes_per_second counts the same 33 logical bytes per point. MemoryRead is the read
// half alone (12 bytes per point).
std::uint32_t sumWords(const std::uint32_t* __restrict words, std::size_t n) {
    std::uint32_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sum += words[i];
    }
    return sum;
}

// The mixes' read half, block by block: `write(base, m, sum)` stores block [base, base + m), and
// sum (of the block's words) is what keeps the reads from being dropped. A multiple of 64 points,
// so MemoryStreamsFullLines' blocks stay line-aligned.
constexpr std::size_t kMixBlock = 256;

template <typename Write>
void forEachMixBlock(const std::uint32_t* words, std::size_t n, Write write) {
    for (std::size_t base = 0; base < n; base += kMixBlock) {
        const std::size_t m = std::min(kMixBlock, n - base);
        write(base, m, sumWords(words + 3 * base, 3 * m));
    }
}

void BM_MemoryRead(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const std::vector<glm::vec3> in = scenePoints(n);
    const auto* words = reinterpret_cast<const std::uint32_t*>(in.data());
    for (auto _ : state) {
        benchmark::DoNotOptimize(sumWords(words, 3 * n));
    }
    setRates(state, state.range(0));
    state.SetBytesProcessed(state.iterations() * state.range(0) * 12);
}

void BM_MemoryStreams(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const std::vector<glm::vec3> in = scenePoints(n);
    const auto* words = reinterpret_cast<const std::uint32_t*>(in.data());
    BatchStorage s(n);
    for (auto _ : state) {
        forEachMixBlock(words, n, [&](std::size_t base, std::size_t m, std::uint32_t sum) {
            const float v = float(sum & 0xffu);
            // One fill per array: a single loop storing five floats and a byte per point does not
            // vectorise (GCC 12 keeps it scalar, ~1.5 ns/point even in cache), which would make
            // this a measure of store instructions rather than of memory.
            for (std::vector<float>* a : {&s.sx, &s.sy, &s.dx, &s.dy, &s.depth}) {
                std::fill_n(a->data() + base, m, v);
            }
            std::fill_n(s.flags.data() + base, m, std::uint8_t(sum));
        });
        benchmark::DoNotOptimize(s.sx.data());
        benchmark::ClobberMemory();
    }
    setBatchRates(state);
}

// The same mix with non-temporal (streaming) stores, which skip reading each output line before
// writing it: 33 bytes of memory traffic per point instead of 54 with write-allocate. The kernel
// itself does not stream (streaming its outputs measured slower at 16M points here, from an L1
// staging block or 16 points at a time, 16- or 64-byte stores), but the floor must not depend on
// that choice.
void BM_MemoryStreamsNonTemporal(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const std::vector<glm::vec3> in = scenePoints(n);
    const auto* words = reinterpret_cast<const std::uint32_t*>(in.data());
    BatchStorage s(n);
    const auto aligned = [](const void* p) {
        return (reinterpret_cast<std::uintptr_t>(p) & 15) == 0;
    };
    if (n % 16 != 0 || !aligned(s.sx.data()) || !aligned(s.sy.data()) || !aligned(s.dx.data()) ||
        !aligned(s.dy.data()) || !aligned(s.depth.data()) || !aligned(s.flags.data())) {
        state.SkipWithError("streaming stores need 16-byte aligned arrays of 16k points");
        return;
    }
    for (auto _ : state) {
        forEachMixBlock(words, n, [&](std::size_t base, std::size_t m, std::uint32_t sum) {
            const __m128 v = _mm_set1_ps(float(sum & 0xffu));
            const __m128i f = _mm_set1_epi8(char(sum));
            float* const arrays[] = {s.sx.data() + base, s.sy.data() + base, s.dx.data() + base,
                                     s.dy.data() + base, s.depth.data() + base};
            for (float* a : arrays) {
                for (std::size_t i = 0; i < m; i += 4) {
                    _mm_stream_ps(a + i, v);
                }
            }
            for (std::size_t i = 0; i < m; i += 16) {
                _mm_stream_si128(reinterpret_cast<__m128i*>(s.flags.data() + base + i), f);
            }
        });
        _mm_sfence();
        benchmark::DoNotOptimize(s.sx.data());
        benchmark::ClobberMemory();
    }
    setBatchRates(state);
}

// The same mix with full-line streaming stores: 64-byte non-temporal stores (AVX-512), each
// writing one whole cache line, after plain stores up to each array's first line boundary
// (std::vector's arrays start 16 bytes into a line here). The 16-byte streaming stores above
// leave every line to be assembled in a write-combining buffer, and measured ~1.6x slower here:
// this is the fastest this core moves the kernel's 33 bytes per point, so it is the floor where
// the CPU has AVX-512.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx512f"))) void streamLines(float* a, std::size_t m, float v) {
    const __m512 vv = _mm512_set1_ps(v);
    for (std::size_t i = 0; i < m; i += 16) {
        _mm512_stream_ps(a + i, vv);
    }
}

__attribute__((target("avx512f"))) void streamLines(std::uint8_t* a, std::size_t m, char v) {
    const __m512i vv = _mm512_set1_epi32(int(0x01010101u * std::uint8_t(v)));
    for (std::size_t i = 0; i < m; i += 64) {
        _mm512_stream_si512(reinterpret_cast<__m512i*>(a + i), vv);
    }
}

// Elements before p's first 64-byte line boundary.
template <typename T> std::size_t toLine(const T* p) {
    return ((64 - reinterpret_cast<std::uintptr_t>(p) % 64) % 64) / sizeof(T);
}

void BM_MemoryStreamsFullLines(benchmark::State& state) {
    if (batchIsa() != BatchIsa::Avx512) {
        state.SkipWithError("64-byte streaming stores need AVX-512");
        return;
    }
    const auto n = std::size_t(state.range(0));
    const std::vector<glm::vec3> in = scenePoints(n);
    const auto* words = reinterpret_cast<const std::uint32_t*>(in.data());
    BatchStorage s(n);
    float* const arrays[] = {s.sx.data(), s.sy.data(), s.dx.data(), s.dy.data(), s.depth.data()};
    std::uint8_t* const flags = s.flags.data();
    for (auto _ : state) {
        for (float* a : arrays) {
            std::fill_n(a, std::min(n, toLine(a)), 0.0f);
        }
        std::fill_n(flags, std::min(n, toLine(flags)), std::uint8_t{0});
        float v = 0.0f;
        forEachMixBlock(words, n, [&](std::size_t base, std::size_t m, std::uint32_t sum) {
            v = float(sum & 0xffu);
            for (float* a : arrays) {
                const std::size_t start = toLine(a) + base;
                if (start < n) {
                    streamLines(a + start, std::min(m, n - start) / 16 * 16, v);
                }
            }
            const std::size_t start = toLine(flags) + base;
            if (start < n) {
                streamLines(flags + start, std::min(m, n - start) / 64 * 64, char(sum));
            }
        });
        // The last partial line of each array, with plain stores.
        for (float* a : arrays) {
            const std::size_t head = std::min(n, toLine(a));
            const std::size_t end = head + (n - head) / 16 * 16;
            std::fill(a + end, a + n, v);
        }
        const std::size_t head = std::min(n, toLine(flags));
        std::fill(flags + head + (n - head) / 64 * 64, flags + n, std::uint8_t(v));
        _mm_sfence();
        benchmark::DoNotOptimize(s.sx.data());
        benchmark::ClobberMemory();
    }
    setBatchRates(state);
}
#endif

// Large worlds: a camera 1e7 m from the origin, targets 1 m to 1 km away inside the view. The
// counter max_err_px is the worst distance to the long double reference over all points.
struct LargeWorld {
    glm::dmat4 view, projection;
    glm::dvec3 eye;
    std::vector<glm::dvec3> targets;
};

LargeWorld largeWorld(std::size_t n) {
    LargeWorld w;
    w.eye = {1e7 + 0.37, 3e6 - 0.21, -2e6 + 0.13};
    const glm::dvec3 forward = glm::normalize(glm::dvec3(0.3, -0.1, -1.0));
    w.view = glm::lookAt(w.eye, w.eye + forward, glm::dvec3(0, 1, 0));
    w.projection = glm::dmat4(glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 1e5f));
    const glm::dmat4 toWorld = glm::inverse(w.view);
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double depth = std::pow(10.0, 1.5 * (u(rng) + 1.0)); // 1 m .. 1 km
        const glm::dvec4 eye(0.9 * u(rng) * depth, 0.5 * u(rng) * depth, -depth, 1.0);
        w.targets.push_back(glm::dvec3(toWorld * eye));
    }
    return w;
}

// The targets as a float-only pipeline holds them: quantised to about 1 m at 1e7.
std::vector<glm::vec3> floatTargets(const LargeWorld& w) {
    std::vector<glm::vec3> in(w.targets.size());
    std::transform(w.targets.begin(), w.targets.end(), in.begin(),
                   [](const glm::dvec3& p) { return glm::vec3(p); });
    return in;
}

double worstError(const std::vector<ClipResult>& got, const LargeWorld& w) {
    double worst = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        const test::ReferenceResult ref =
            test::referenceProject(w.targets[i], w.projection * w.view, kViewport);
        worst = std::max(worst, double(std::hypot(got[i].screen.x - ref.screenX,
                                                  got[i].screen.y - ref.screenY)));
    }
    return worst;
}

double worstError(const ClipBatchOutput& out, const LargeWorld& w) {
    std::vector<ClipResult> results(w.targets.size());
    for (std::size_t i = 0; i < results.size(); ++i) {
        results[i] = clipResultAt(out, i);
    }
    return worstError(results, w);
}

void BM_LargeWorldFloat(benchmark::State& state) {
    const LargeWorld w = largeWorld(std::size_t(state.range(0)));
    const std::vector<glm::vec3> in = floatTargets(w);
    const glm::mat4 viewProj(w.projection * w.view);
    const std::vector<ClipResult> out = timePerPoint(
        state, in, [&](const glm::vec3& p) { return projectAndClip(p, viewProj, kViewport); });
    state.counters["max_err_px"] = worstError(out, w);
}

// The same float inputs through the batch kernel: its filter sends nearly every point to the
// exact path here, because the coordinates (1e7) dwarf the distances to the camera.
void BM_LargeWorldFloatBatch(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const LargeWorld w = largeWorld(n);
    const std::vector<glm::vec3> in = floatTargets(w);
    const glm::mat4 viewProj(w.projection * w.view);
    BatchStorage storage = timeBatch(state, [&](const ClipBatchOutput& out) {
        projectAndClipBatch(in.data(), n, viewProj, kViewport, {}, out);
    });
    setRates(state, state.range(0));
    state.counters["max_err_px"] = worstError(storage.out(), w);
}

void BM_LargeWorldBaseline(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const LargeWorld w = largeWorld(n);
    const std::vector<glm::vec3> in = floatTargets(w);
    const glm::mat4 viewProj(w.projection * w.view);
    const std::vector<BaselineResult> out = timePerPoint(state, in, [&](const glm::vec3& p) {
        return projectAndClipBaseline(p, viewProj, kViewport);
    });
    std::vector<ClipResult> results(n);
    for (std::size_t i = 0; i < n; ++i) {
        results[i].screen = out[i].screen;
    }
    state.counters["max_err_px"] = worstError(results, w);
}

void BM_LargeWorldCameraRelative(benchmark::State& state) {
    const LargeWorld w = largeWorld(std::size_t(state.range(0)));
    const glm::dvec3 eye = cameraPosition(w.view);
    const glm::mat4 atOrigin = viewProjAtOrigin(w.view, w.projection);
    const std::vector<ClipResult> out = timePerPoint(state, w.targets, [&](const glm::dvec3& p) {
        return projectAndClipCameraRelative(p, eye, atOrigin, kViewport);
    });
    state.counters["max_err_px"] = worstError(out, w);
}

// Camera-relative through the batch kernel: double subtraction pass, then the float batch.
void BM_LargeWorldCameraRelativeBatch(benchmark::State& state) {
    const auto n = std::size_t(state.range(0));
    const LargeWorld w = largeWorld(n);
    const glm::dvec3 eye = cameraPosition(w.view);
    const glm::mat4 atOrigin = viewProjAtOrigin(w.view, w.projection);
    std::vector<glm::vec3> relative(n);
    BatchStorage storage = timeBatch(state, [&](const ClipBatchOutput& out) {
        toCameraRelative(w.targets.data(), n, eye, relative.data());
        projectAndClipBatch(relative.data(), n, atOrigin, kViewport, {}, out);
    });
    setRates(state, state.range(0));
    state.counters["max_err_px"] = worstError(storage.out(), w);
}

void BM_LargeWorldDouble(benchmark::State& state) {
    const LargeWorld w = largeWorld(std::size_t(state.range(0)));
    const glm::dmat4 viewProj = w.projection * w.view;
    const std::vector<ClipResult> out = timePerPoint(state, w.targets, [&](const glm::dvec3& p) {
        return projectAndClipDouble(p, viewProj, kViewport);
    });
    state.counters["max_err_px"] = worstError(out, w);
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(kInCache)->Arg(kOutOfCache);
}

// isa: -1 automatic (what the default build does), 0 baseline SSE2, 1 AVX2, 2 AVX-512.
void batchSizes(benchmark::internal::Benchmark* b) {
    b->ArgNames({"points", "isa"});
    for (std::int64_t isa : {-1, 0, 1, 2}) {
        b->Args({kInCache, isa})->Args({kOutOfCache, isa});
    }
}

BENCHMARK(BM_Baseline)->Apply(sizes);
BENCHMARK(BM_GlmProject)->Apply(sizes);
BENCHMARK(BM_ScalarRobust)->Apply(sizes);
BENCHMARK(BM_Batch)->Apply(batchSizes);
BENCHMARK(BM_BatchSoA)->Apply(sizes);
BENCHMARK(BM_MemoryRead)->Apply(sizes);
BENCHMARK(BM_MemoryStreams)->Apply(sizes);
BENCHMARK(BM_MemoryStreamsNonTemporal)->Apply(sizes);
#if defined(__x86_64__) && defined(__GNUC__)
BENCHMARK(BM_MemoryStreamsFullLines)->Apply(sizes);
#endif
BENCHMARK(BM_LargeWorldBaseline)->Arg(kInCache);
BENCHMARK(BM_LargeWorldFloat)->Arg(kInCache);
BENCHMARK(BM_LargeWorldFloatBatch)->Arg(kInCache);
BENCHMARK(BM_LargeWorldCameraRelative)->Arg(kInCache);
BENCHMARK(BM_LargeWorldCameraRelativeBatch)->Arg(kInCache);
BENCHMARK(BM_LargeWorldDouble)->Arg(kInCache);

} // namespace
} // namespace cliphud

BENCHMARK_MAIN();
