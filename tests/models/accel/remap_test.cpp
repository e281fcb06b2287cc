// The remap block: bit-exact with the kernel (float32 maps on 32-bit streams),
// the maps taken win_rows/2 lines behind the image, window misses in the
// report; its frame takes (H + win_rows/2) x W cycles: xf's documented 1080p
// bilinear point (WIN_ROWS 64, 300 MHz: 7.2 ms).
#include <gtest/gtest.h>

#include <cmath>

#include "models/kernels/remap.h"
#include "stereovp/model/remap.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

using sc_core::sc_time;

struct Rig {
    std::unique_ptr<StreamBlock> block;
    AxiStreamChannel src{"src", 8, 64, test::kStreamClock}, mapx{"mapx", 32, 64, test::kStreamClock}, mapy{"mapy", 32, 64, test::kStreamClock}, out{"out", 8, 64, test::kStreamClock};
    explicit Rig(nlohmann::json cfg) : block(make_hls_block(test::block_config("remap", "remap", cfg))) {
        block->connect("s_axis", &src);
        block->connect("s_axis_mapx", &mapx);
        block->connect("s_axis_mapy", &mapy);
        block->connect("m_axis", &out);
    }
};

// A gentle rotation and a shift of up to `rows` rows.
void wavy_maps(int w, int h, double rows, kernels::MapImage& mx, kernels::MapImage& my) {
    mx = kernels::MapImage(w, h);
    my = kernels::MapImage(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            mx.at(x, y) = float(x + 0.37 * std::sin(y * 0.3) - 0.2);
            my.at(x, y) = float(y + rows * std::sin(x * 0.2) + 0.13);
        }
}

TEST(RemapBlock, StreamsTheKernelsOutputTakingTheMapsHalfAWindowLate) {
    Rig rig(nlohmann::json{{"win_rows", 8}});
    test::Bench bench("bench", {rig.block.get()});
    const kernels::Image8 src = test::texture(40, 20, 9);
    kernels::MapImage mx, my;
    wavy_maps(40, 20, 2.0, mx, my);  // within the window's 3 complete rows below
    kernels::RemapParams p;
    p.win_rows = 8;
    kernels::RemapStats in_window;
    kernels::remap(src, mx, my, p, &in_window);
    EXPECT_EQ(in_window.window_misses, 0u);
    sc_time busy;
    bench.body = [&](test::Bench& b) {
        b.start(0, 40, 20);
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::sc_spawn([&] { test::feed(rig.src, src, 33); });
        sc_core::sc_spawn([&] { test::feed(rig.mapx, mx, 160); });
        sc_core::sc_spawn([&] { test::feed(rig.mapy, my, 100); });
        bool framing = false;
        EXPECT_EQ(test::collect(rig.out, 40, 20, &framing), kernels::remap(src, mx, my, p));
        EXPECT_TRUE(framing);
        busy = sc_core::sc_time_stamp() - t0;
        // Rows 6 down: outside a window of 8 rows.
        wavy_maps(40, 20, 6.0, mx, my);
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { test::feed(rig.src, src, 40); });
        sc_core::sc_spawn([&] { test::feed(rig.mapx, mx, 160); });
        sc_core::sc_spawn([&] { test::feed(rig.mapy, my, 160); });
        EXPECT_EQ(test::collect(rig.out, 40, 20), kernels::remap(src, mx, my, p));
    };
    bench.run();
    const auto rep = rig.block->report();
    model::remap::Params mp;
    mp.win_rows = 8;
    const int depth = model::remap::default_latency(mp);
    EXPECT_EQ(rep.at("first_pixel_latency_cycles"), 4 * 40 + depth) << "win_rows/2 rows";
    EXPECT_NEAR(busy.to_seconds() / 10e-9, (20 + 4) * 40 + depth, 4.0);
    kernels::RemapStats stats;
    kernels::remap(src, mx, my, p, &stats);
    EXPECT_GT(stats.window_misses, 0u);
    EXPECT_EQ(rep.at("window_misses"), stats.window_misses);
    EXPECT_EQ(rep.at("bram18k"), 4) << "four banks of 5 x 33 pixels";
}

TEST(RemapBlock, ReproducesTheDocumented1080pPoint) {
    Rig rig(nlohmann::json{{"win_rows", 64}, {"clock", 300000000}, {"max_width", 1920}, {"max_height", 1080}});
    test::Bench bench("bench", {rig.block.get()});
    const kernels::Image8 src = test::texture(1920, 1080, 10);
    kernels::MapImage mx, my;
    wavy_maps(1920, 1080, 20.0, mx, my);
    sc_time busy;
    bench.body = [&](test::Bench& b) {
        b.start(0, 1920, 1080);
        const sc_time t0 = sc_core::sc_time_stamp();
        sc_core::sc_spawn([&] { test::feed(rig.src, src, 1920); });
        sc_core::sc_spawn([&] { test::feed(rig.mapx, mx, 7680); });
        sc_core::sc_spawn([&] { test::feed(rig.mapy, my, 7680); });
        test::collect(rig.out, 1920, 1080);
        busy = sc_core::sc_time_stamp() - t0;
    };
    bench.run();
    // (1080 + 32) x 1920 cycles = 7.117 ms; xf documents 7.2 ms (its "max latency").
    EXPECT_NEAR(busy.to_seconds() * 1e3, 7.117, 0.002);
    EXPECT_NEAR(busy.to_seconds() * 1e3, 7.2, 0.1);
    EXPECT_EQ(rig.block->report().at("bram18k"), 64) << "xf's resource table";
}

}  // namespace
}  // namespace stereovp
