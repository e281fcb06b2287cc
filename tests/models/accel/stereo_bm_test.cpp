// The stereo_bm block: bit-exact with the kernel (16-bit output lines, packets
// not aligned to lines), its registers latched at ap_start and a rejected
// search range; its frame takes W x H x ndisp/PU cycles: every 1080p point of
// xf's performance table (300 MHz), and the fill of r+1 rows and pixels plus
// the pipeline depth (DESIGN.md).
#include <gtest/gtest.h>

#include "models/kernels/stereo_bm.h"
#include "stereovp/model/stereo_bm.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace sr = regs::stereo_bm;
using sc_core::sc_time;

struct Rig {
    std::unique_ptr<StreamBlock> block;
    std::unique_ptr<AxiStreamChannel> left, right, out;
    Rig(const std::string& name, nlohmann::json cfg) : block(make_hls_block(test::block_config(name, "stereo_bm", cfg))) {
        left = std::make_unique<AxiStreamChannel>((name + "_l").c_str(), 8, 64, test::kStreamClock);
        right = std::make_unique<AxiStreamChannel>((name + "_r").c_str(), 8, 64, test::kStreamClock);
        out = std::make_unique<AxiStreamChannel>((name + "_o").c_str(), 16, 64, test::kStreamClock);
        block->connect("s_axis_left", left.get());
        block->connect("s_axis_right", right.get());
        block->connect("m_axis_disp", out.get());
    }
};

TEST(StereoBMBlock, StreamsTheKernelsDisparitiesWithTheLatchedRegisters) {
    Rig rig("sbm", {{"window", 5}, {"ndisp", 16}, {"parallel_units", 8}, {"ii", 2}});
    test::Bench bench("bench", {rig.block.get()});
    const kernels::Image8 l = test::texture(48, 20, 1), r = test::texture(48, 20, 2);
    kernels::StereoBMParams p;
    p.window = 5, p.num_disparities = 16;
    sc_time first;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, sr::UNIQUENESS_RATIO::offset), 15u) << "xf's default uniquenessRatio";
        EXPECT_EQ(b.rd(0, sr::TEXTURE_THRESHOLD::offset), 10u);
        b.wr(0, sr::TEXTURE_THRESHOLD::offset, 0);
        b.wr(0, sr::UNIQUENESS_RATIO::offset, 0);
        b.start(0, 48, 20);
        sc_core::sc_spawn([&] { test::feed(*rig.left, l, 37); });
        sc_core::sc_spawn([&] { test::feed(*rig.right, r, 61); });
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::wait(sc_time(50, sc_core::SC_NS));
        b.wr(0, sr::MIN_DISPARITY::offset, 3);  // while running: the next frame's
        bool framing = false;
        p.texture_threshold = 0, p.uniqueness_ratio = 0;
        EXPECT_EQ(test::collect_as<uint16_t>(*rig.out, 48, 20, &framing), kernels::stereo_bm(l, r, p));
        EXPECT_TRUE(framing);
        first = sc_core::sc_time_stamp() - t0;
        b.start(0, 48, 20);
        sc_core::sc_spawn([&] { test::feed(*rig.left, l, 48); });
        sc_core::sc_spawn([&] { test::feed(*rig.right, r, 48); });
        p.min_disparity = 3;
        EXPECT_EQ(test::collect_as<uint16_t>(*rig.out, 48, 20), kernels::stereo_bm(l, r, p));
        b.wr(0, sr::MIN_DISPARITY::offset, 4090);  // 4090 + 16 candidates pass 4095: no Q12.4 code
        b.start(0, 48, 20);
        sc_core::wait(sc_time(1, sc_core::SC_US));
        EXPECT_TRUE(b.rd(0, sr::CTRL::offset) & sr::CTRL::AP_DONE::mask) << "rejected: done at once";
    };
    bench.run();
    const auto rep = rig.block->report();
    EXPECT_EQ(rep.at("frames"), 2);
    EXPECT_EQ(rep.at("rejected_starts"), 1);
    EXPECT_EQ(rep.at("writes_while_running"), 1);
    model::stereo_bm::Params mp;
    mp.window = 5, mp.ndisp = 16, mp.parallel_units = 8;
    const int depth = model::stereo_bm::default_latency(mp);
    EXPECT_EQ(rep.at("first_pixel_latency_cycles"), (3 * 48 + 3) * 2 + depth) << "r+1 rows and pixels at ii 2";
    EXPECT_NEAR(first.to_seconds() / 10e-9, 48 * 20 * 2 + (3 * 48 + 3) * 2 + depth, 4.0);
}

// xf's StereoBM performance table, 1920x1080 at 300 MHz: latency = ROWS x COLS x NDISP/PU cycles.
TEST(StereoBMBlock, ReproducesEveryDocumented1080pPoint) {
    struct Point {
        int window, ndisp, pu;
        double ms;
    };
    const std::vector<Point> points = {{5, 16, 2, 55.296}, {9, 32, 4, 55.296}, {11, 32, 32, 6.912},
                                       {15, 48, 16, 20.736}, {15, 128, 32, 27.648}, {21, 64, 16, 27.648}};
    std::vector<std::unique_ptr<Rig>> rigs;
    std::vector<StreamBlock*> blocks;
    for (const Point& pt : points) {
        rigs.push_back(std::make_unique<Rig>("hd_" + std::to_string(pt.window) + "_" + std::to_string(pt.ndisp),
                                             nlohmann::json{{"window", pt.window}, {"ndisp", pt.ndisp},
                                                            {"parallel_units", pt.pu}, {"ii", pt.ndisp / pt.pu},
                                                            {"clock", 300000000}, {"max_width", 1920},
                                                            {"max_height", 1080}}));
        blocks.push_back(rigs.back()->block.get());
    }
    test::Bench bench("bench", blocks);
    const kernels::Image8 l = test::texture(1920, 1080, 3), r = test::texture(1920, 1080, 4);
    std::vector<sc_time> busy(points.size());
    bench.body = [&](test::Bench& b) {
        for (std::size_t i = 0; i < points.size(); ++i) {
            Rig& rig = *rigs[i];
            b.start(unsigned(i), 1920, 1080);
            const sc_time t0 = sc_core::sc_time_stamp();
            sc_core::sc_spawn([&] { test::feed(*rig.left, l, 1920); });
            sc_core::sc_spawn([&] { test::feed(*rig.right, r, 1920); });
            test::collect_as<uint16_t>(*rig.out, 1920, 1080);
            busy[i] = sc_core::sc_time_stamp() - t0;
        }
    };
    bench.run();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto rep = rigs[i]->block->report();
        const uint64_t cycles = rep.at("frame_cycles");
        EXPECT_DOUBLE_EQ(double(cycles) / 300e6 * 1e3, points[i].ms) << "window " << points[i].window;
        // Measured: the frame plus its fill, at the 3333 ps the simulator's clock period rounds to.
        const double fill = double(rep.at("first_pixel_latency_cycles").get<uint64_t>());
        EXPECT_NEAR(busy[i].to_seconds() / 3.333e-9, double(cycles) + fill, 2.0 * (double(cycles) / 1e6 + 2));
    }
}

}  // namespace
}  // namespace stereovp
