// The adsw_refine block: bit-exact with the frame kernel, DELTA, SEG_TOLERANCE
// and MIN_VOTES latched at ap_start, and the frame time: W x H cycles plus a
// lag of vote_window / 2 + 1 rows (the centred voting window's look-ahead, and
// the voted row the inpainting needs whole before its first pixel leaves) plus
// the pipeline depth.
#include <gtest/gtest.h>

#include "models/kernels/adsw_refine.h"
#include "stereovp/model/adsw_refine.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace rr = regs::adsw_refine;
using sc_core::sc_time;

kernels::DisparityWordImage words(int w, int h, unsigned seed) {
    kernels::DisparityWordImage img(w, h);
    std::mt19937 rng(seed);
    for (auto& v : img.pixels) v = uint16_t((rng() % 3 * 4 + 2) | (rng() % 2) << 8);
    return img;
}

kernels::AdswRefineParams kernel_params(int delta, int tol, int votes) {
    kernels::AdswRefineParams p;
    p.size = 7;
    p.max_disparity = 16;
    p.delta = delta;
    p.seg_tolerance = tol;
    p.min_votes = votes;
    return p;
}

TEST(AdswRefineBlock, StreamsTheRefinedMapWithTheLatchedParameters) {
    auto block = make_hls_block(test::block_config("refine", "adsw_refine", {{"vote_window", 7}, {"max_disparity", 16}}));
    AxiStreamChannel left("left", 16, 16, test::kStreamClock), right("right", 16, 16, test::kStreamClock);
    AxiStreamChannel out("out", 8, 16, test::kStreamClock);
    block->connect("s_axis_disp_left", &left);
    block->connect("s_axis_disp_right", &right);
    block->connect("m_axis", &out);
    test::Bench bench("bench", {block.get()});
    const auto l = words(40, 20, 3), r = words(40, 20, 4);
    sc_time first_frame;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, rr::DELTA::offset), 2u);
        EXPECT_EQ(b.rd(0, rr::SEG_TOLERANCE::offset), 1u);
        EXPECT_EQ(b.rd(0, rr::MIN_VOTES::offset), 1u);
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { test::feed(left, l, 50); });
        sc_core::sc_spawn([&] { test::feed(right, r, 80); });
        const sc_time t0 = sc_core::sc_time_stamp();
        bool framing = false;
        EXPECT_EQ(test::collect(out, 40, 20, &framing), kernels::adsw_refine(l, r, kernel_params(2, 1, 1)));
        EXPECT_TRUE(framing);
        first_frame = sc_core::sc_time_stamp() - t0;
        b.wr(0, rr::DELTA::offset, 0);
        b.wr(0, rr::SEG_TOLERANCE::offset, 0);
        b.wr(0, rr::MIN_VOTES::offset, 4000);
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { test::feed(left, l, 40); });
        sc_core::sc_spawn([&] { test::feed(right, r, 40); });
        EXPECT_EQ(test::collect(out, 40, 20), kernels::adsw_refine(l, r, kernel_params(1, 0, 49)))
            << "DELTA 0 reads as 1, MIN_VOTES above the window's 49 pixels as 49";
    };
    bench.run();
    model::adsw_refine::Params p;
    p.vote_window = 7;
    const double cycles = first_frame.to_seconds() / 10e-9;
    EXPECT_NEAR(cycles, 40 * 20 + (7 / 2 + 1) * 40 + model::adsw_refine::default_latency(p), 2.0);
    const auto rep = block->report();
    EXPECT_EQ(rep.at("frames"), 2);
}

}  // namespace
}  // namespace stereovp
