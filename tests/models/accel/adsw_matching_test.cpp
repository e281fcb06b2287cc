// The adsw_matching block: both maps bit-exact with the frame kernel, the
// run-time registers latched at ap_start, ii from Pdis x Prow, and the frame
// time: (W x H + lag) x ii cycles plus the pipeline depth, the lag being the
// centred window's half height in rows (window / 2) and half its width plus
// max_disparity pixels (the
// right-reference map looks that far ahead in the left image).
#include <gtest/gtest.h>

#include "models/kernels/adsw_matching.h"
#include "stereovp/model/adsw_matching.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace mr = regs::adsw_matching;
using sc_core::sc_time;

kernels::RecordImage records(int w, int h, unsigned seed) {
    kernels::RecordImage img(w, h);
    std::mt19937 rng(seed);
    for (auto& r : img.pixels) r = uint16_t(rng() & 0xFFF);
    return img;
}

kernels::AdswMatchingParams kernel_params(int k, int s, int d) {
    kernels::AdswMatchingParams p;
    p.size = 5;
    p.max_disparity = d;
    p.weight_limit = k;
    p.spatial_shift = s;
    return p;
}

TEST(AdswMatchingBlock, StreamsBothMapsWithTheLatchedParameters) {
    const nlohmann::json extra = {{"window", 5}, {"max_disparity", 7}, {"parallel_disparities", 4}, {"parallel_rows", 5},
                                  {"ii", 2}};
    auto block = make_hls_block(test::block_config("match", "adsw_matching", extra));
    AxiStreamChannel left("left", 16, 16, test::kStreamClock), right("right", 16, 16, test::kStreamClock);
    AxiStreamChannel out_l("out_l", 16, 16, test::kStreamClock), out_r("out_r", 16, 16, test::kStreamClock);
    block->connect("s_axis_left", &left);
    block->connect("s_axis_right", &right);
    block->connect("m_axis_disp_left", &out_l);
    block->connect("m_axis_disp_right", &out_r);
    test::Bench bench("bench", {block.get()});
    const auto l = records(30, 12, 1), r = records(30, 12, 2);
    sc_time first_frame;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, mr::MAX_DISPARITY::offset), 7u) << "resets to the synthesised range";
        EXPECT_EQ(b.rd(0, mr::WEIGHT_LIMIT::offset), 3u);
        EXPECT_EQ(b.rd(0, mr::SPATIAL_SHIFT::offset), 2u);
        b.start(0, 30, 12);
        sc_core::sc_spawn([&] { test::feed(left, l, 26); });
        sc_core::sc_spawn([&] { test::feed(right, r, 60); });
        const sc_time t0 = sc_core::sc_time_stamp();
        const auto expect = kernels::adsw_match(l, r, kernel_params(3, 2, 7));
        // Both maps leave together, a line on each stream: read them side by side.
        bool framing_l = false, framing_r = false;
        kernels::DisparityWordImage got_r;
        sc_core::sc_event right_done;
        bool right_finished = false;
        sc_core::sc_spawn([&] {
            got_r = test::collect_as<uint16_t>(out_r, 30, 12, &framing_r);
            right_finished = true;
            right_done.notify();
        });
        const auto got_l = test::collect_as<uint16_t>(out_l, 30, 12, &framing_l);
        if (!right_finished) sc_core::wait(right_done);
        EXPECT_EQ(got_l, expect.left);
        EXPECT_EQ(got_r, expect.right);
        EXPECT_TRUE(framing_l && framing_r);
        first_frame = sc_core::sc_time_stamp() - t0;
        b.wr(0, mr::WEIGHT_LIMIT::offset, 1);
        b.wr(0, mr::SPATIAL_SHIFT::offset, 0);
        b.wr(0, mr::MAX_DISPARITY::offset, 200);  // above the synthesised range: searches 0..7
        b.start(0, 30, 12);
        sc_core::sc_spawn([&] { test::feed(left, r, 30); });
        sc_core::sc_spawn([&] { test::feed(right, l, 30); });
        const auto expect2 = kernels::adsw_match(r, l, kernel_params(1, 0, 7));
        right_finished = false;
        sc_core::sc_spawn([&] {
            got_r = test::collect_as<uint16_t>(out_r, 30, 12);
            right_finished = true;
            right_done.notify();
        });
        EXPECT_EQ(test::collect_as<uint16_t>(out_l, 30, 12), expect2.left);
        if (!right_finished) sc_core::wait(right_done);
        EXPECT_EQ(got_r, expect2.right);
    };
    bench.run();
    model::adsw_matching::Params p;
    p.window = 5;
    p.max_disparity = 7;
    p.parallel_disparities = 4;
    p.parallel_rows = 5;
    p.ii = 2;
    const double cycles = first_frame.to_seconds() / 10e-9;
    const int lag = 2 * 30 + 2 + 7;
    EXPECT_NEAR(cycles, (30 * 12 + lag) * 2 + model::adsw_matching::default_latency(p), 4.0);
    const auto rep = block->report();
    EXPECT_EQ(rep.at("frames"), 2);
    EXPECT_EQ(rep.at("bram18k"), 4) << "two memories of 64 words x 4 rows x 12 bits: 48 bits, two 512x36 RAMB18 each";
}

}  // namespace
}  // namespace stereovp
