// The rectify_map block: a source block whose two map streams equal the
// kernel's maps for the Q12.20 words latched at ap_start, one pixel per clock.
#include <gtest/gtest.h>

#include <cstring>

#include "models/kernels/rectify_map.h"
#include "stereovp/model/rectify_map.h"
#include "sw/lib/stereo_calibration.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace rm = regs::rectify_map;
using sc_core::sc_time;

TEST(RectifyMapBlock, StreamsTheKernelsMapsForTheLatchedCamera) {
    auto block = make_hls_block(test::block_config("rectmap", "rectify_map", {{"dist_coeffs", 5}}));
    AxiStreamChannel mapx("mapx", 32, 64, test::kStreamClock), mapy("mapy", 32, 64, test::kStreamClock);
    block->connect("m_axis_mapx", &mapx);
    block->connect("m_axis_mapy", &mapy);
    test::Bench bench("bench", {block.get()});
    kernels::RectifyMapInputs in;
    const double k[9] = {60, 0, 31.5, 0, 61, 16.2, 0, 0, 1}, ir[9] = {0.0167, 0.0002, -0.52, -0.0001, 0.0166, -0.27,
                                                                        0.0003, -0.0002, 1.001};
    const double dist[5] = {-0.2, 0.05, 0.001, -0.002, 0.01};
    for (int i = 0; i < 9; ++i) in.camera[i] = stereo_fixed_word(k[i], 20), in.inv_rotation[i] = stereo_fixed_word(ir[i], 20);
    for (int i = 0; i < 5; ++i) in.dist[i] = stereo_fixed_word(dist[i], 20);
    kernels::RectifyMapParams p;
    p.max_width = 64, p.max_height = 32;
    const kernels::RectifyMaps want = kernels::rectify_map(in, p, 64, 32);
    sc_time busy;
    bench.body = [&](test::Bench& b) {
        for (uint32_t i = 0; i < 9; ++i) {
            b.wr(0, rm::CAMERA_MATRIX::offset + i * rm::CAMERA_MATRIX::stride, uint32_t(in.camera[i]));
            b.wr(0, rm::INV_ROTATION::offset + i * rm::INV_ROTATION::stride, uint32_t(in.inv_rotation[i]));
        }
        for (uint32_t i = 0; i < 8; ++i) b.wr(0, rm::DIST_COEFFS::offset + i * rm::DIST_COEFFS::stride, uint32_t(in.dist[i]));
        b.start(0, 64, 32);
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::sc_spawn([&] {
            bool framing = false;
            EXPECT_EQ(test::collect_as<float>(mapy, 64, 32, &framing), want.y);
            EXPECT_TRUE(framing);
        });
        bool framing = false;
        EXPECT_EQ(test::collect_as<float>(mapx, 64, 32, &framing), want.x);
        EXPECT_TRUE(framing);
        sc_core::wait(sc_time(10, sc_core::SC_NS));
        busy = sc_core::sc_time_stamp() - t0;
        b.wr(0, rm::CAMERA_MATRIX::offset, 0);
    };
    bench.run();
    const auto rep = block->report();
    model::rectify_map::Params mp;
    EXPECT_NEAR(busy.to_seconds() / 10e-9, 64 * 32 + model::rectify_map::default_latency(mp), 4.0);
    EXPECT_EQ(rep.at("frames"), 1);
    EXPECT_EQ(rep.at("resources").at("dsp"), 76) << "32x32-bit products of the five-coefficient model";
}

}  // namespace
}  // namespace stereovp
