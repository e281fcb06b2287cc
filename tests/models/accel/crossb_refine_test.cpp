// The crossb_refine block: bit-exact with the frame kernel, TAU and DELTA
// latched at ap_start, and the frame time: (W x H + lag) x ii cycles plus the
// pipeline depth, the lag being max_arm + 1 rows (the regions' look-ahead of
// max_arm rows, and the voted row the inpainting needs whole before its first
// pixel leaves).
#include <gtest/gtest.h>

#include "models/kernels/crossb_refine.h"
#include "stereovp/model/crossb_refine.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace cr = regs::crossb_refine;
using sc_core::sc_time;

kernels::CrossDisparityImage words(int w, int h, unsigned seed) {
    kernels::CrossDisparityImage img(w, h);
    std::mt19937 rng(seed);
    for (auto& v : img.pixels) v = uint16_t(rng() % 4 | (rng() % 3 * 50) << 8);
    return img;
}

kernels::CrossbRefineParams kernel_params(int tau, int delta) {
    kernels::CrossbRefineParams p = kernels::CrossbRefineParams::with_arm(3);
    p.max_disparity = 16;
    p.tau = tau;
    p.delta = delta;
    return p;
}

TEST(CrossbRefineBlock, StreamsTheRefinedMapWithTheLatchedParameters) {
    const nlohmann::json extra = {{"max_arm", 3}, {"max_disparity", 16}, {"parallel_disparities", 17}};
    auto block = make_hls_block(test::block_config("refine", "crossb_refine", extra));
    AxiStreamChannel left("left", 16, 16, test::kStreamClock), right("right", 16, 16, test::kStreamClock);
    AxiStreamChannel out("out", 8, 16, test::kStreamClock);
    block->connect("s_axis_disp_left", &left);
    block->connect("s_axis_disp_right", &right);
    block->connect("m_axis", &out);
    test::Bench bench("bench", {block.get()});
    const auto l = words(40, 20, 3), r = words(40, 20, 4);
    sc_time first_frame;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, cr::TAU::offset), 20u);
        EXPECT_EQ(b.rd(0, cr::DELTA::offset), 2u);
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { test::feed(left, l, 50); });
        sc_core::sc_spawn([&] { test::feed(right, r, 80); });
        const sc_time t0 = sc_core::sc_time_stamp();
        bool framing = false;
        EXPECT_EQ(test::collect(out, 40, 20, &framing), kernels::crossb_refine(l, r, kernel_params(20, 2)));
        EXPECT_TRUE(framing);
        first_frame = sc_core::sc_time_stamp() - t0;
        b.wr(0, cr::TAU::offset, 60);
        b.wr(0, cr::DELTA::offset, 0);
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { test::feed(left, l, 40); });
        sc_core::sc_spawn([&] { test::feed(right, r, 40); });
        EXPECT_EQ(test::collect(out, 40, 20), kernels::crossb_refine(l, r, kernel_params(60, 1)))
            << "DELTA 0 reads as 1";
    };
    bench.run();
    const auto p = model::crossb_refine::from_config(test::block_config("refine", "crossb_refine", extra));
    const double cycles = first_frame.to_seconds() / 10e-9;
    EXPECT_NEAR(cycles, 40 * 20 + (3 + 1) * 40 + model::crossb_refine::default_latency(p), 2.0);
    const auto rep = block->report();
    EXPECT_EQ(rep.at("frames"), 2);
}

}  // namespace
}  // namespace stereovp
