// The sgbm block: bit-exact with the kernel, P1/P2 latched at ap_start and a
// start with penalties outside xf's range rejected; its frame takes
// W x H x 2 ndisp/PU cycles: xf's documented point (1080p, 64 disparities,
// PU 32, 200 MHz: 42 ms).
#include <gtest/gtest.h>

#include "models/kernels/sgbm.h"
#include "stereovp/model/sgbm.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace sg = regs::sgbm;
using sc_core::sc_time;

struct Rig {
    std::unique_ptr<StreamBlock> block;
    AxiStreamChannel left{"l", 8, 64, test::kStreamClock}, right{"r", 8, 64, test::kStreamClock}, out{"o", 8, 64, test::kStreamClock};
    explicit Rig(nlohmann::json cfg) : block(make_hls_block(test::block_config("sgbm", "sgbm", cfg))) {
        block->connect("s_axis_left", &left);
        block->connect("s_axis_right", &right);
        block->connect("m_axis_disp", &out);
    }
};

TEST(SgbmBlock, StreamsTheKernelsDisparitiesWithTheLatchedPenalties) {
    Rig rig(nlohmann::json{{"ndisp", 16}, {"parallel_units", 8}, {"ii", 4}, {"directions", 3}});
    test::Bench bench("bench", {rig.block.get()});
    const kernels::Image8 l = test::texture(40, 18, 5), r = test::texture(40, 18, 6);
    kernels::SgbmParams p;
    p.num_disparities = 16, p.directions = 3;
    sc_time first;
    bench.body = [&](test::Bench& b) {
        EXPECT_EQ(b.rd(0, sg::P1::offset), 20u);
        EXPECT_EQ(b.rd(0, sg::P2::offset), 40u);
        b.start(0, 40, 18);
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::sc_spawn([&] { test::feed(rig.left, l, 29); });
        sc_core::sc_spawn([&] { test::feed(rig.right, r, 40); });
        sc_core::wait(sc_time(20, sc_core::SC_NS));
        b.wr(0, sg::P1::offset, 7);
        EXPECT_EQ(test::collect(rig.out, 40, 18), kernels::sgbm(l, r, p));
        first = sc_core::sc_time_stamp() - t0;
        b.start(0, 40, 18);
        sc_core::sc_spawn([&] { test::feed(rig.left, l, 40); });
        sc_core::sc_spawn([&] { test::feed(rig.right, r, 40); });
        p.p1 = 7;
        EXPECT_EQ(test::collect(rig.out, 40, 18), kernels::sgbm(l, r, p));
        b.wr(0, sg::P2::offset, 101);
        b.start(0, 40, 18);
        sc_core::wait(sc_time(1, sc_core::SC_US));
        EXPECT_TRUE(b.rd(0, sg::CTRL::offset) & sg::CTRL::AP_DONE::mask) << "rejected: done at once";
    };
    bench.run();
    const auto rep = rig.block->report();
    EXPECT_EQ(rep.at("frames"), 2);
    EXPECT_EQ(rep.at("rejected_starts"), 1);
    model::sgbm::Params mp;
    mp.ndisp = 16, mp.parallel_units = 8;
    const int depth = model::sgbm::default_latency(mp);
    EXPECT_EQ(rep.at("first_pixel_latency_cycles"), (2 * 40 + 2) * 4 + depth) << "census: 2 rows and 2 pixels";
    EXPECT_NEAR(first.to_seconds() / 10e-9, 40 * 18 * 4 + (2 * 40 + 2) * 4 + depth, 4.0);
    EXPECT_EQ(rep.at("bram18k"), 10 + 2 * 16 + 2) << "census rows, and Lr / Lr_min of two paths from above";
}

TEST(SgbmBlock, ReproducesTheDocumented1080pPoint) {
    Rig rig(nlohmann::json{{"ndisp", 64}, {"parallel_units", 32}, {"ii", 4}, {"clock", 200000000}, {"max_width", 1920},
             {"max_height", 1080}});
    test::Bench bench("bench", {rig.block.get()});
    const kernels::Image8 l = test::texture(1920, 1080, 7), r = test::texture(1920, 1080, 8);
    sc_time busy;
    bench.body = [&](test::Bench& b) {
        b.start(0, 1920, 1080);
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::sc_spawn([&] { test::feed(rig.left, l, 1920); });
        sc_core::sc_spawn([&] { test::feed(rig.right, r, 1920); });
        test::collect(rig.out, 1920, 1080);
        busy = sc_core::sc_time_stamp() - t0;
    };
    bench.run();
    const auto rep = rig.block->report();
    EXPECT_EQ(rep.at("frame_cycles"), 1920ull * 1080 * 4);
    // xf: "42 ms"; the model: 41.47 ms of frame and 77 us of fill.
    EXPECT_NEAR(busy.to_seconds() * 1e3, 42.0, 0.5);
    EXPECT_EQ(rep.at("bram18k"), 205) << "xf's resource table";
    EXPECT_EQ(rep.at("resources").at("dsp"), 141) << "xf's resource table";
}

}  // namespace
}  // namespace stereovp
