// The camera's cross-clock FIFO against the analysis of a Gray-pointer FIFO
// written once per pixel clock and read once per PL clock: the smallest depth
// that loses nothing, what a reader that has not asked yet keeps, and the frame
// markers of a line that lost its first or last pixel.
#include "models/stream/cdc_fifo.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

namespace stereovp {
namespace {

constexpr uint64_t kW = 640;

CdcFifo::Line line(uint64_t first_ps, bool user = false, bool last = false) {
    CdcFifo::Line l;
    l.pixels.resize(kW);
    std::iota(l.pixels.begin(), l.pixels.end(), uint8_t{0});
    l.first_ps = first_ps;
    l.user = user;
    l.last = last;
    return l;
}

struct Clocks {
    uint64_t w, r, pace, h_blank;
    unsigned sync;
};

// A reader always ready: kept pixel k of a line starting at t0 is read at
// t0 + d_wr + k x pace, and its word is free for the writer d_rw later, so the
// write side sees, before pixel k, k - #{j : s + j x pace <= k x w} words in use
// (s = d_wr + d_rw). That grows with k: the largest need is pixel W-1's, plus
// the word it takes. d_wr = w + (sync + 2) r and d_rw = r + (sync + 1) w are the
// pointer paths of gen/templates/stereovp_axis_async_fifo.v.j2.
uint64_t analytic_min_depth(const Clocks& s) {
    const int64_t span = int64_t((s.sync + 2) * s.w + (s.sync + 3) * s.r);
    const int64_t last = int64_t((kW - 1) * s.w) - span;
    const int64_t freed = last < 0 ? 0 : last / int64_t(s.pace) + 1;
    return kW - uint64_t(freed);
}

// `lines` lines, each asked for by a reader ready since time 0.
uint64_t lost_with(const Clocks& s, uint64_t depth, int lines) {
    CdcFifo fifo(CdcFifo::Timing{s.w, s.r, s.sync, depth});
    fifo.set_read_pace(s.pace);
    const uint64_t line_ps = (kW + s.h_blank) * s.w;
    for (int y = 0; y < lines; ++y) fifo.offer(line(uint64_t(y) * line_ps));
    CdcFifo::Delivered d;
    while (fifo.take(0, d)) {
    }
    return fifo.lost();
}

TEST(CdcFifo, SmallestLosslessDepthIsTheAnalyticOne) {
    // 125 MHz pixel clock into a 100 MHz block at II 1, and two slower readers.
    for (const Clocks& s : {Clocks{8000, 10000, 10000, 200, 2}, Clocks{8000, 10000, 10000, 200, 3},
                           Clocks{6734, 10000, 10000, 400, 2}, Clocks{5000, 10000, 20000, 2000, 2}}) {
        // The line must drain in its blanking, or the need grows line by line.
        ASSERT_LE(kW * s.pace, (kW + s.h_blank) * s.w);
        const uint64_t need = analytic_min_depth(s);
        SCOPED_TRACE("w " + std::to_string(s.w) + " pace " + std::to_string(s.pace) + " need " + std::to_string(need));
        // About W x (1 - f_read / f_write) plus the synchronisers' round trip.
        const double rate_part = double(kW) * (1.0 - double(s.w) / double(s.pace));
        EXPECT_GE(double(need), rate_part);
        EXPECT_LE(double(need), rate_part + double((s.sync + 3) * s.r + (s.sync + 2) * s.w) / double(s.pace) + 1);
        EXPECT_EQ(lost_with(s, need, 8), 0u);
        // One word short: the last pixel of every line finds the FIFO full.
        EXPECT_EQ(lost_with(s, need - 1, 8), 8u);
        CdcFifo fifo(CdcFifo::Timing{s.w, s.r, s.sync, need});
        fifo.set_read_pace(s.pace);
        fifo.offer(line(0));
        CdcFifo::Delivered d;
        ASSERT_TRUE(fifo.take(0, d));
        EXPECT_EQ(fifo.max_fill(), need);
        EXPECT_EQ(d.pixels.size(), kW);
    }
}

TEST(CdcFifo, AReaderThatHasNotAskedKeepsTheFirstDepthPixels) {
    CdcFifo fifo(CdcFifo::Timing{8000, 10000, 2, 64});
    fifo.offer(line(0, true, false));
    fifo.offer(line((kW + 160) * 8000, false, true));
    // Asked after both lines are in: nothing was read while they arrived.
    CdcFifo::Delivered d;
    ASSERT_TRUE(fifo.take(10 * (kW + 160) * 8000, d));
    EXPECT_EQ(d.pixels.size(), 64u);
    EXPECT_EQ(d.pixels[63], 63);
    EXPECT_TRUE(d.user);
    EXPECT_FALSE(d.last);
    EXPECT_EQ(d.first_visible_ps, 8000u + 4 * 10000u);
    EXPECT_EQ(fifo.lost(), 2 * kW - 64);
    EXPECT_EQ(fifo.first_loss_ps(), 64u * 8000u);
    // The second line lost everything, its TLAST too: nothing more to read.
    EXPECT_FALSE(fifo.take(20 * (kW + 160) * 8000, d));
}

TEST(CdcFifo, LossesAreFixedByTheTimeTheyArriveWithoutAReader) {
    CdcFifo fifo(CdcFifo::Timing{8000, 10000, 2, 16});
    uint64_t calls = 0, reported = 0;
    fifo.set_loss_hook([&](uint64_t at, uint64_t in_line, uint64_t total) {
        ++calls;
        reported = total;
        EXPECT_EQ(at, 16u * 8000u);
        EXPECT_EQ(in_line, kW - 16);
    });
    fifo.offer(line(0));
    fifo.settle(100 * 8000);  // pixels 0..99 in: 16 kept, 84 lost so far
    EXPECT_EQ(fifo.lost(), 84u);
    EXPECT_EQ(calls, 0u);  // the line is not decided yet
    fifo.settle(kW * 8000);
    EXPECT_EQ(fifo.lost(), kW - 16);
    CdcFifo::Delivered d;
    ASSERT_TRUE(fifo.take(kW * 8000, d));
    EXPECT_EQ(calls, 1u);
    EXPECT_EQ(reported, kW - 16);
}

}  // namespace
}  // namespace stereovp
