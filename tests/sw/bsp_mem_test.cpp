// The firmware's memset/memcpy/memmove (sw/bsp/mem.c, compiled for the host
// as bsp_*) against the host libc's: every destination and source alignment
// 0..31, every length 0..300, some large lengths, overlaps in both directions.
// Each case runs on a whole buffer with random contents and compares all of
// it, so a byte written outside the destination fails too; the sanitized
// build also catches any read or write outside the caller's ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

extern "C" {
void* bsp_memset(void* dst, int c, size_t n);
void* bsp_memcpy(void* dst, const void* src, size_t n);
void* bsp_memmove(void* dst, const void* src, size_t n);
}

namespace {

constexpr size_t kAlignments = 32;
constexpr size_t kMaxShort = 300;
// Crosses the 64-byte unrolled loop, the word loop and both byte loops with
// every remainder, and runs many unrolled iterations.
const size_t kLarge[] = {4096, 4096 + 63, 65536 + 13, (1u << 20) + 7};

// 64-byte aligned storage, so offsets 0..31 are the alignments 0..31.
struct Buffer {
    explicit Buffer(size_t n) : raw(n + 64), base(raw.data() + (64 - reinterpret_cast<uintptr_t>(raw.data()) % 64)) {}
    std::vector<unsigned char> raw;
    unsigned char* base;
};

// xorshift64: cheap enough to refill every buffer for each of ~800k cases.
struct Rng {
    uint64_t state;
    uint64_t next() {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return state;
    }
};

void fill_random(unsigned char* p, size_t n, Rng& rng) {
    for (size_t i = 0; i < n; i += 8) {
        const uint64_t v = rng.next();
        std::memcpy(p + i, &v, std::min<size_t>(8, n - i));
    }
}

TEST(BspMem, MemsetEveryAlignmentAndLength) {
    const size_t size = kAlignments + kMaxShort + kAlignments;
    Buffer got(size), want(size);
    Rng rng{1};
    for (int c : {0x00, 0x5A, 0xFF, 0x1A5, -1}) {  // only the low byte counts
        for (size_t off = 0; off < kAlignments; ++off) {
            for (size_t n = 0; n <= kMaxShort; ++n) {
                fill_random(want.base, size, rng);
                std::memcpy(got.base, want.base, size);
                std::memset(want.base + off, c, n);
                ASSERT_EQ(bsp_memset(got.base + off, c, n), got.base + off);
                ASSERT_EQ(std::memcmp(got.base, want.base, size), 0) << "c " << c << " offset " << off << " n " << n;
            }
        }
    }
}

TEST(BspMem, MemcpyEveryAlignmentPairAndLength) {
    const size_t size = kAlignments + kMaxShort + kAlignments;
    Buffer src(size), got(size), want(size);
    Rng rng{2};
    fill_random(src.base, size, rng);
    for (size_t doff = 0; doff < kAlignments; ++doff) {
        for (size_t soff = 0; soff < kAlignments; ++soff) {
            for (size_t n = 0; n <= kMaxShort; ++n) {
                fill_random(want.base, size, rng);
                std::memcpy(got.base, want.base, size);
                std::memcpy(want.base + doff, src.base + soff, n);
                ASSERT_EQ(bsp_memcpy(got.base + doff, src.base + soff, n), got.base + doff);
                ASSERT_EQ(std::memcmp(got.base, want.base, size), 0) << "dst " << doff << " src " << soff << " n " << n;
            }
        }
    }
}

// d = s + delta within one buffer: delta < 0 copies downwards over the source
// (forward copy), delta > 0 upwards (backward copy), |delta| < n overlaps.
TEST(BspMem, MemmoveOverlapsBothWays) {
    const size_t margin = 48;
    const size_t size = margin + kAlignments + kMaxShort + margin;
    Buffer got(size), want(size);
    Rng rng{3};
    for (size_t soff = 0; soff < 16; ++soff) {
        for (size_t n = 0; n <= kMaxShort; ++n) {
            for (long delta = -static_cast<long>(margin); delta <= static_cast<long>(margin); ++delta) {
                fill_random(want.base, size, rng);
                std::memcpy(got.base, want.base, size);
                const size_t s = margin + soff, d = static_cast<size_t>(static_cast<long>(s) + delta);
                std::memmove(want.base + d, want.base + s, n);
                ASSERT_EQ(bsp_memmove(got.base + d, got.base + s, n), got.base + d);
                ASSERT_EQ(std::memcmp(got.base, want.base, size), 0) << "src " << s << " delta " << delta << " n " << n;
            }
        }
    }
}

TEST(BspMem, LargeLengths) {
    Rng rng{4};
    for (size_t n : kLarge) {
        const size_t size = n + 2 * kAlignments;
        Buffer src(size), got(size), want(size);
        fill_random(src.base, size, rng);
        // An aligned pair, a misaligned pair and each side misaligned alone.
        for (auto [doff, soff] : {std::pair<size_t, size_t>{0, 0}, {3, 11}, {8, 1}, {5, 16}}) {
            fill_random(want.base, size, rng);
            std::memcpy(got.base, want.base, size);
            std::memcpy(want.base + doff, src.base + soff, n);
            bsp_memcpy(got.base + doff, src.base + soff, n);
            ASSERT_EQ(std::memcmp(got.base, want.base, size), 0) << "memcpy n " << n << " dst " << doff << " src " << soff;

            std::memset(want.base + soff, 0xC3, n);
            bsp_memset(got.base + soff, 0xC3, n);
            ASSERT_EQ(std::memcmp(got.base, want.base, size), 0) << "memset n " << n << " offset " << soff;
        }
        // Overlapping by all but a few bytes, both ways, aligned and not.
        for (size_t shift : {1u, 8u, 13u}) {
            Buffer g(n + shift), w(n + shift);
            fill_random(w.base, n + shift, rng);
            std::memcpy(g.base, w.base, n + shift);
            std::memmove(w.base + shift, w.base, n);
            bsp_memmove(g.base + shift, g.base, n);
            ASSERT_EQ(std::memcmp(g.base, w.base, n + shift), 0) << "memmove up n " << n << " shift " << shift;
            std::memmove(w.base, w.base + shift, n);
            bsp_memmove(g.base, g.base + shift, n);
            ASSERT_EQ(std::memcmp(g.base, w.base, n + shift), 0) << "memmove down n " << n << " shift " << shift;
        }
    }
}

}  // namespace
