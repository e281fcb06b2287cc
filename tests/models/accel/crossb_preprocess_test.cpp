// The crossb_preprocess block: bit-exact with the frame kernel (32-bit
// records, packets not aligned to lines) at two tophat radii, and the frame
// time of a window block of 4 r + 5 rows: W x H cycles plus the fill of
// R = 2 r + 2 rows and R pixels (a centred window: output (x, y) needs input
// (x + R, y + R)) and the catalog's pipeline depth.
#include <gtest/gtest.h>

#include "models/kernels/crossb_preprocess.h"
#include "stereovp/model/crossb_preprocess.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

using sc_core::sc_time;

void streams_records_at_radius(int r, int clog2_line) {
    const nlohmann::json config = test::block_config("pre", "crossb_preprocess", {{"tophat_radius", r}});
    auto block = make_hls_block(config);
    AxiStreamChannel in("in", 8, 16, test::kStreamClock), out("out", 32, 16, test::kStreamClock);
    block->connect("s_axis", &in);
    block->connect("m_axis", &out);
    test::Bench bench("bench", {block.get()});
    const kernels::Image8 a = test::texture(40, 25, 5), b2 = test::texture(33, 10, 6);
    const auto p = kernels::CrossbPreprocessParams::with_radius(r);
    sc_time first_frame;
    bench.body = [&](test::Bench& b) {
        b.start(0, 40, 25);
        sc_core::sc_spawn([&] { test::feed(in, a, 50); });
        const sc_time t0 = sc_core::sc_time_stamp();
        bool framing = false;
        EXPECT_EQ(test::collect_as<uint32_t>(out, 40, 25, &framing), kernels::crossb_preprocess(a, p));
        EXPECT_TRUE(framing);
        first_frame = sc_core::sc_time_stamp() - t0;
        b.start(0, 33, 10);
        sc_core::sc_spawn([&] { test::feed(in, b2, 33); });
        EXPECT_EQ(test::collect_as<uint32_t>(out, 33, 10), kernels::crossb_preprocess(b2, p));
    };
    bench.run();
    const auto mp = model::crossb_preprocess::from_config(config);
    EXPECT_EQ(model::crossb_preprocess::latency(mp), 5 + 2 * clog2_line);
    const double cycles = first_frame.to_seconds() / 10e-9;
    EXPECT_NEAR(cycles, 40 * 25 + (2 * r + 2) * 40 + 2 * r + 2 + model::crossb_preprocess::latency(mp), 2.0);
    EXPECT_EQ(block->report().at("frames"), 2);
}

TEST(CrossbPreprocessBlock, StreamsRecordsAtTheSeedsRadius) { streams_records_at_radius(3, 3); }

TEST(CrossbPreprocessBlock, StreamsRecordsAtRadiusOne) { streams_records_at_radius(1, 2); }

}  // namespace
}  // namespace stereovp
