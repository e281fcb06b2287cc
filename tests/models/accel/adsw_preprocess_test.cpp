// The adsw_preprocess block: bit-exact with the frame kernel (16-bit records,
// packets not aligned to lines), MAD_LOW/MAD_HIGH latched at ap_start, and the
// frame time of a 7x7 window block: W x H cycles plus the fill of R = 3 rows,
// 3 pixels (the centred window's look-ahead) and the catalog's pipeline depth.
#include <gtest/gtest.h>

#include "models/kernels/adsw_preprocess.h"
#include "stereovp/model/adsw_preprocess.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace ar = regs::adsw_preprocess;
using sc_core::sc_time;

kernels::AdswPreprocessParams thresholds(int low, int high) {
    kernels::AdswPreprocessParams p;
    p.mad_low = low;
    p.mad_high = high;
    return p;
}

TEST(AdswPreprocessBlock, StreamsRecordsWithTheLatchedThresholds) {
    auto block = make_hls_block(test::block_config("pre", "adsw_preprocess"));
    AxiStreamChannel in("in", 8, 16, test::kStreamClock), out("out", 16, 16, test::kStreamClock);
    block->connect("s_axis", &in);
    block->connect("m_axis", &out);
    test::Bench bench("bench", {block.get()});
    const kernels::Image8 a = test::texture(40, 21, 5), b2 = test::texture(33, 10, 6);
    sc_time first_frame;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, ar::MAD_LOW::offset), 4u);
        EXPECT_EQ(b.rd(0, ar::MAD_HIGH::offset), 12u);
        b.wr(0, ar::MAD_LOW::offset, 60);
        b.wr(0, ar::MAD_HIGH::offset, 90);
        b.start(0, 40, 21);
        sc_core::sc_spawn([&] { test::feed(in, a, 50); });
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::wait(sc_time(100, sc_core::SC_NS));
        b.wr(0, ar::MAD_HIGH::offset, 10);  // while running: applies to the next frame
        bool framing = false;
        EXPECT_EQ(test::collect_as<uint16_t>(out, 40, 21, &framing), kernels::adsw_preprocess(a, thresholds(60, 90)));
        EXPECT_TRUE(framing);
        first_frame = sc_core::sc_time_stamp() - t0;
        b.start(0, 33, 10);
        sc_core::sc_spawn([&] { test::feed(in, b2, 33); });
        EXPECT_EQ(test::collect_as<uint16_t>(out, 33, 10), kernels::adsw_preprocess(b2, thresholds(60, 60)))
            << "MAD_HIGH below MAD_LOW acts as MAD_LOW";
    };
    bench.run();
    const model::adsw_preprocess::Params p;
    const double cycles = first_frame.to_seconds() / 10e-9;
    EXPECT_NEAR(cycles, 40 * 21 + 3 * 40 + 3 + model::adsw_preprocess::latency(p), 2.0);
    const auto r = block->report();
    EXPECT_EQ(r.at("frames"), 2);
    EXPECT_EQ(r.at("writes_while_running"), 1);
    EXPECT_EQ(r.at("bram18k"), 2) << "6 rows x 8 bits = 48-bit words x 64 columns: two 512x36 RAMB18";
}

}  // namespace
}  // namespace stereovp
