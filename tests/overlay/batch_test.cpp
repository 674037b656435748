// projectAndClipBatch: the same results as projectAndClip, for every layout and length.

#include "expect.h"
#include "scenes.h"

#include "overlay/projection.h"
#include "overlay/projection_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace cliphud::test {
namespace {

struct BatchBuffers {
    explicit BatchBuffers(std::size_t n) : sx(n), sy(n), dx(n), dy(n), depth(n), flags(n) {}
    ClipBatchOutput out() {
        return {sx.data(), sy.data(), dx.data(), dy.data(), depth.data(), flags.data()};
    }
    std::vector<float> sx, sy, dx, dy, depth;
    std::vector<std::uint8_t> flags;
};

bool identical(const ClipResult& a, const ClipResult& b) {
    return std::memcmp(&a.screen, &b.screen, sizeof a.screen) == 0 &&
           std::memcmp(&a.direction, &b.direction, sizeof a.direction) == 0 &&
           std::memcmp(&a.depth, &b.depth, sizeof a.depth) == 0 && a.valid == b.valid &&
           a.wasInside == b.wasInside && a.behind == b.behind;
}

// Every hard-case input at once, in lengths that cut vector lanes and the 256-point blocks.
std::vector<glm::vec3> hardInputs(std::size_t n) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const glm::vec3 cases[] = {{0, 0, -5},      {5, 0, -5},         {5.0005f, 0, -5},
                               {15, 2.5f, -5},  {10, 10, -5},       {0, 0, 5},
                               {-3, 0, 5},      {0, 3, 5},          {2, 1, 0},
                               {2, 1, -1e-30f}, {2, 1, 1e-30f},     {0.02f, 0.01f, -0.05f},
                               {20, 10, -200},  {0.03f, 0, -0.15f}, {nan, 0, -5},
                               {inf, 0, -5},    {0, -inf, -5},      {1e30f, -1e30f, 1e30f},
                               {1e-40f, 0, 0}};
    std::vector<glm::vec3> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& c = cases[i % (sizeof cases / sizeof cases[0])];
        v[i] = c * (1.0f + 0.001f * float(i / 19)); // vary a little beyond the first round
    }
    return v;
}

TEST(Batch, MatchesScalarBitForBitAtEveryLengthAndInstructionSet) {
    ClipOptions o;
    o.safeArea = {30, 10, 50, 70};
    for (BatchIsa isa :
         {BatchIsa::Baseline, BatchIsa::Avx2, BatchIsa::Avx512, BatchIsa::Automatic}) {
        for (std::size_t n : {1u, 2u, 3u, 7u, 16u, 17u, 255u, 256u, 257u, 1000u}) {
            const std::vector<glm::vec3> in = hardInputs(n);
            BatchBuffers b(n);
            projectAndClipBatch(in.data(), n, glUnit(), kFullHd, o, b.out(), isa);
            for (std::size_t i = 0; i < n; ++i) {
                const ClipResult scalar = projectAndClip(in[i], glUnit(), kFullHd, o);
                EXPECT_TRUE(identical(clipResultAt(b.out(), i), scalar))
                    << "isa " << int(isa) << " n " << n << " i " << i;
            }
        }
    }
}

// Over 2^20 + 37 points (hard cases, varied), each instruction set, the tail block included.
TEST(Batch, MillionPointsMatchScalarForEveryInstructionSet) {
    const std::size_t n = (std::size_t{1} << 20) + 37;
    const std::vector<glm::vec3> in = hardInputs(n);
    ClipOptions o;
    o.safeArea = {30, 10, 50, 70};
    std::vector<ClipResult> scalar(n);
    for (std::size_t i = 0; i < n; ++i) {
        scalar[i] = projectAndClip(in[i], glUnit(), kFullHd, o);
    }
    for (BatchIsa isa : {BatchIsa::Baseline, BatchIsa::Avx2, BatchIsa::Avx512}) {
        BatchBuffers b(n);
        projectAndClipBatch(in.data(), n, glUnit(), kFullHd, o, b.out(), isa);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < n; ++i) {
            mismatches += !identical(clipResultAt(b.out(), i), scalar[i]);
        }
        EXPECT_EQ(mismatches, 0u) << "isa " << int(isa);
    }
}

// The kernel aligns its vector stores to screenX's cache line, recomputing an overlapping head
// and tail chunk: every offset within a line, arrays at different offsets, and lengths around
// the 16-point chunks and 1024-point blocks must still give each point its scalar result.
TEST(Batch, MatchesScalarAtEveryOutputAlignment) {
    ClipOptions o;
    o.safeArea = {30, 10, 50, 70};
    constexpr std::size_t kMaxN = 2100;
    const std::vector<glm::vec3> in = hardInputs(kMaxN);
    std::vector<ClipResult> scalar(kMaxN);
    for (std::size_t i = 0; i < kMaxN; ++i) {
        scalar[i] = projectAndClip(in[i], glUnit(), kFullHd, o);
    }
    // Room for kMaxN elements at any offset of up to 31 floats; the guard values must survive.
    constexpr std::size_t kPad = 32;
    constexpr float kGuard = -12345.0f;
    for (BatchIsa isa : {BatchIsa::Baseline, BatchIsa::Avx2, BatchIsa::Avx512}) {
        for (std::size_t n : {16u, 17u, 31u, 33u, 1023u, 1040u, 1049u, 2100u}) {
            for (std::size_t offset = 0; offset < 16; ++offset) {
                // screenX at `offset`, the others shifted further so some share its line offset
                // and some do not.
                const std::size_t offsets[] = {offset, offset,      offset + 3,
                                               offset, offset + 16, (offset * 7) % 16};
                std::vector<std::vector<float>> arrays(5, std::vector<float>(kMaxN + kPad, kGuard));
                std::vector<std::uint8_t> flags(kMaxN + kPad, 0xee);
                const ClipBatchOutput out{
                    arrays[0].data() + offsets[0], arrays[1].data() + offsets[1],
                    arrays[2].data() + offsets[2], arrays[3].data() + offsets[3],
                    arrays[4].data() + offsets[4], flags.data() + offsets[5]};
                projectAndClipBatch(in.data(), n, glUnit(), kFullHd, o, out, isa);
                std::size_t mismatches = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    mismatches += !identical(clipResultAt(out, i), scalar[i]);
                }
                EXPECT_EQ(mismatches, 0u)
                    << "isa " << int(isa) << " n " << n << " offset " << offset;
                for (std::size_t a = 0; a < 5; ++a) {
                    EXPECT_EQ(arrays[a][offsets[a] + n], kGuard) << "array " << a << " overrun";
                    if (offsets[a] > 0) {
                        EXPECT_EQ(arrays[a][offsets[a] - 1], kGuard) << "array " << a;
                    }
                }
                EXPECT_EQ(flags[offsets[5] + n], 0xee);
            }
        }
    }
}

TEST(Batch, InstructionSetIsCappedAtWhatTheCpuHas) {
    const BatchIsa widest = batchIsa();
    EXPECT_NE(widest, BatchIsa::Automatic);
    EXPECT_EQ(batchIsa(BatchIsa::Baseline), BatchIsa::Baseline);
    EXPECT_LE(int(batchIsa(BatchIsa::Avx512)), int(widest));
}

TEST(Batch, StructureOfArraysMatchesPacked) {
    const std::size_t n = 777;
    const std::vector<glm::vec3> in = hardInputs(n);
    std::vector<float> x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = in[i].x, y[i] = in[i].y, z[i] = in[i].z;
    }
    for (BatchIsa isa : {BatchIsa::Baseline, BatchIsa::Avx2, BatchIsa::Avx512}) {
        BatchBuffers packed(n), soa(n);
        projectAndClipBatch(in.data(), n, glUnit(), kFullHd, {}, packed.out(), isa);
        projectAndClipBatch(x.data(), y.data(), z.data(), n, glUnit(), kFullHd, {}, soa.out(), isa);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_TRUE(identical(clipResultAt(packed.out(), i), clipResultAt(soa.out(), i)));
        }
    }
}

TEST(Batch, UnusableMatrixOrViewportFillsInvalid) {
    const std::size_t n = 33;
    const std::vector<glm::vec3> in = hardInputs(n);
    glm::mat4 bad = glUnit();
    bad[3][0] = std::numeric_limits<float>::infinity();
    BatchBuffers b(n);
    projectAndClipBatch(in.data(), n, bad, kFullHd, {}, b.out());
    for (std::size_t i = 0; i < n; ++i) {
        expectInvalid(clipResultAt(b.out(), i), {960, 540});
    }
    projectAndClipBatch(in.data(), n, glUnit(), Viewport{5, 6, 0, 100}, {}, b.out());
    for (std::size_t i = 0; i < n; ++i) {
        expectInvalid(clipResultAt(b.out(), i), {5, 56});
    }
}

TEST(Batch, EmptyBatchTouchesNothing) {
    const ClipBatchOutput none{nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
    projectAndClipBatch(static_cast<const glm::vec3*>(nullptr), 0, glUnit(), kFullHd, {}, none);
    projectAndClipBatch(nullptr, nullptr, nullptr, 0, glUnit(), kFullHd, {}, none);
    SUCCEED();
}

TEST(Batch, FlagsMatchFields) {
    const std::vector<glm::vec3> in = hardInputs(19);
    BatchBuffers b(19);
    projectAndClipBatch(in.data(), in.size(), glUnit(), kFullHd, {}, b.out());
    EXPECT_EQ(b.flags[0], kClipValid | kClipWasInside); // dead centre
    EXPECT_EQ(b.flags[5], kClipValid | kClipBehind);    // straight behind
    EXPECT_EQ(b.flags[3], kClipValid);                  // outside in front
    EXPECT_EQ(b.flags[14], 0);                          // NaN
}

} // namespace
} // namespace cliphud::test
