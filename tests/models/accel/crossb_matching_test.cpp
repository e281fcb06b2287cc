// The crossb_matching block: both maps bit-exact with the frame kernel, the
// run-time registers latched at ap_start, and at ii 3 (8 candidates on 3 units) the frame time:
// (W x H + lag) x ii cycles plus the pipeline depth, the lag being the
// regions' L rows below the centre and L + max_disparity pixels (the right-reference map
// looks that far ahead in the left image).
#include <gtest/gtest.h>

#include "models/kernels/crossb_matching.h"
#include "stereovp/model/crossb_matching.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace cm = regs::crossb_matching;
using sc_core::sc_time;

kernels::CrossRecordImage records(int w, int h, unsigned seed) {
    kernels::CrossRecordImage img(w, h);
    std::mt19937 rng(seed);
    for (auto& r : img.pixels) r = kernels::crossb::record(int(rng() % 4) * 30, int(rng() & 63), int(rng() & 63));
    return img;
}

kernels::CrossbMatchingParams kernel_params(int tau, int weight, int d) {
    kernels::CrossbMatchingParams p = kernels::CrossbMatchingParams::with_arm(3);
    p.tau = tau;
    p.tophat_weight = weight;
    p.max_disparity = d;
    return p;
}

TEST(CrossbMatchingBlock, StreamsBothMapsWithTheLatchedParameters) {
    const nlohmann::json extra = {{"max_arm", 3}, {"max_disparity", 7}, {"parallel_disparities", 3}, {"ii", 3}};
    auto block = make_hls_block(test::block_config("match", "crossb_matching", extra));
    AxiStreamChannel left("left", 32, 16, test::kStreamClock), right("right", 32, 16, test::kStreamClock);
    AxiStreamChannel out_l("out_l", 16, 16, test::kStreamClock), out_r("out_r", 16, 16, test::kStreamClock);
    block->connect("s_axis_left", &left);
    block->connect("s_axis_right", &right);
    block->connect("m_axis_disp_left", &out_l);
    block->connect("m_axis_disp_right", &out_r);
    test::Bench bench("bench", {block.get()});
    const auto l = records(30, 12, 1), r = records(30, 12, 2);
    sc_time first_frame;
    // Both maps leave together, a line on each stream: read them side by side.
    const auto collect_both = [&](kernels::CrossDisparityImage& got_l, kernels::CrossDisparityImage& got_r, bool* framing) {
        sc_core::sc_event right_done;
        bool right_finished = false;
        sc_core::sc_spawn([&] {
            got_r = test::collect_as<uint16_t>(out_r, 30, 12);
            right_finished = true;
            right_done.notify();
        });
        got_l = test::collect_as<uint16_t>(out_l, 30, 12, framing);
        if (!right_finished) sc_core::wait(right_done);
    };
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, cm::MAX_DISPARITY::offset), 7u) << "resets to the synthesised range";
        EXPECT_EQ(b.rd(0, cm::TAU::offset), 20u);
        EXPECT_EQ(b.rd(0, cm::TOPHAT_WEIGHT::offset), 1u);
        b.start(0, 30, 12);
        sc_core::sc_spawn([&] { test::feed(left, l, 26); });
        sc_core::sc_spawn([&] { test::feed(right, r, 60); });
        const sc_time t0 = sc_core::sc_time_stamp();
        kernels::CrossDisparityImage got_l, got_r;
        bool framing = false;
        collect_both(got_l, got_r, &framing);
        const auto expect = kernels::crossb_match(l, r, kernel_params(20, 1, 7));
        EXPECT_EQ(got_l, expect.left);
        EXPECT_EQ(got_r, expect.right);
        EXPECT_TRUE(framing);
        first_frame = sc_core::sc_time_stamp() - t0;
        b.wr(0, cm::TAU::offset, 0);
        b.wr(0, cm::TOPHAT_WEIGHT::offset, 3);
        b.wr(0, cm::MAX_DISPARITY::offset, 200);  // above the synthesised range: searches 0..7
        b.start(0, 30, 12);
        sc_core::sc_spawn([&] { test::feed(left, r, 30); });
        sc_core::sc_spawn([&] { test::feed(right, l, 30); });
        collect_both(got_l, got_r, nullptr);
        const auto expect2 = kernels::crossb_match(r, l, kernel_params(1, 3, 7));
        EXPECT_EQ(got_l, expect2.left) << "TAU 0 reads as 1";
        EXPECT_EQ(got_r, expect2.right);
    };
    bench.run();
    const auto p = model::crossb_matching::from_config(test::block_config("match", "crossb_matching", extra));
    const double cycles = first_frame.to_seconds() / 10e-9;
    const int lag = 3 * 30 + 3 + 7;
    EXPECT_NEAR(cycles, (30 * 12 + lag) * 3 + model::crossb_matching::default_latency(p), 4.0);
    const auto rep = block->report();
    EXPECT_EQ(rep.at("frames"), 2);
}

}  // namespace
}  // namespace stereovp
