// The xsobel_prefilter block: bit-exact with the frame kernel (an odd height,
// packets not aligned to lines), PRE_FILTER_CAP latched at ap_start, and the
// frame time of a 3x3 window block: W x H cycles plus the fill, R = (k-1)/2 rows
// + R pixels (the centred window's look-ahead) + the catalog's pipeline depth.
#include <gtest/gtest.h>

#include "models/kernels/xsobel_prefilter.h"
#include "stereovp/model/xsobel_prefilter.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace xr = regs::xsobel_prefilter;
using sc_core::sc_time;

kernels::XSobelParams cap(int c) {
    kernels::XSobelParams p;
    p.pre_filter_cap = c;
    return p;
}

TEST(XSobelPrefilterBlock, StreamsTheKernelsOutputWithTheLatchedCap) {
    auto block = make_hls_block(test::block_config("xsobel", "xsobel_prefilter"));
    AxiStreamChannel in("in", 8, 16, 100000000), out("out", 8, 16, 100000000);
    block->connect("s_axis", &in);
    block->connect("m_axis", &out);
    test::Bench bench("bench", {block.get()});
    const kernels::Image8 a = test::texture(40, 21, 7), b2 = test::texture(33, 10, 8);
    sc_time first_frame;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, xr::PRE_FILTER_CAP::offset), 31u) << "reset: StereoBM's default preFilterCap";
        b.start(0, 40, 21);
        sc_core::sc_spawn([&] { test::feed(in, a, 50); });
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::wait(sc_time(100, sc_core::SC_NS));
        b.wr(0, xr::PRE_FILTER_CAP::offset, 9);  // while running: applies to the next frame
        bool framing = false;
        EXPECT_EQ(test::collect(out, 40, 21, &framing), kernels::xsobel_prefilter(a, cap(31)));
        EXPECT_TRUE(framing);
        first_frame = sc_core::sc_time_stamp() - t0;
        b.start(0, 33, 10);
        sc_core::sc_spawn([&] { test::feed(in, b2, 33); });
        EXPECT_EQ(test::collect(out, 33, 10), kernels::xsobel_prefilter(b2, cap(9)));
        b.wr(0, xr::PRE_FILTER_CAP::offset, 0);
        b.start(0, 33, 10);
        sc_core::sc_spawn([&] { test::feed(in, b2, 64); });
        EXPECT_EQ(test::collect(out, 33, 10), kernels::xsobel_prefilter(b2, cap(1))) << "0 reads as 1";
    };
    bench.run();
    const model::xsobel_prefilter::Params p;
    const double cycles = first_frame.to_seconds() / 10e-9;
    EXPECT_NEAR(cycles, 40 * 21 + 1 * 40 + 1 + model::xsobel_prefilter::latency(p), 2.0);
    const auto r = block->report();
    EXPECT_EQ(r.at("frames"), 3);
    EXPECT_EQ(r.at("writes_while_running"), 1);
    EXPECT_EQ(r.at("bram18k"), 1) << "2 rows x 8 bits x 64 columns: one RAMB18";
}

}  // namespace
}  // namespace stereovp
