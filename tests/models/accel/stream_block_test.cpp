// Streaming HLS blocks: ap_ctrl_hs semantics, bit-exact output against the
// frame kernels (one block and the whole census chain), the timing physics of
// DESIGN.md, and the documented bad-input behaviour. One simulation per TEST.
#include <gtest/gtest.h>

#include <deque>
#include <memory>

#include "models/kernels/pipeline.h"
#include "stereovp/model/census_transform.h"
#include "stereovp/model/mean_filter.h"
#include "stereovp/regs/lr_check.h"
#include "tests/models/accel/accel_bench.h"

namespace stereovp {
namespace {

namespace k = kernels;
namespace mr = regs::mean_filter;
using sc_core::sc_time;
using test::Bench;
using test::block_config;
using test::collect;
using test::feed;
using test::texture;

// The pipeline depth the catalog gives a 3x3 mean filter (gen/blocks/mean_filter.yaml).
int mean3_depth() {
    model::mean_filter::Params p;
    p.window = 3;
    return model::mean_filter::default_latency(p);
}

TEST(StreamBlock, MeanFilterIsBitExactAndFollowsTheTimingPhysics) {
    auto mean = make_hls_block(block_config("mean", "mean_filter", {{"window", 3}, {"irq", 125}}));
    AxiStreamChannel in("in", 8, 16, 100000000), out("out", 8, 16, 100000000);
    mean->connect("s_axis", &in);
    mean->connect("m_axis", &out);
    Bench bench("bench", {mean.get()});
    const k::Image8 img = texture(40, 20, 1);
    bool irq = false;
    mean->irq.connect([&](bool l) { irq = l; });
    bench.body = [&](Bench& b) {
        EXPECT_EQ(b.rd(0, mr::CTRL::offset), mr::CTRL::AP_IDLE::mask) << "reset: idle";
        b.wr(0, mr::GIE::offset, 1);
        b.wr(0, mr::IER::offset, mr::IER::AP_DONE::mask);
        b.start(0, 40, 20);
        sc_core::wait(sc_time(10, sc_core::SC_NS));
        EXPECT_EQ(b.rd(0, mr::CTRL::offset) & (mr::CTRL::AP_IDLE::mask | mr::CTRL::AP_START::mask),
                  mr::CTRL::AP_START::mask) << "running: ap_start held until ap_ready";
        sc_core::sc_spawn([&] { feed(in, img, 24); });
        const sc_time t0 = sc_core::sc_time_stamp();
        bool framing = false;
        EXPECT_EQ(collect(out, 40, 20, &framing), k::mean_filter(img, k::MeanParams{3}));
        EXPECT_TRUE(framing) << "one line per packet, TUSER first, TLAST last";
        sc_core::wait(sc_time(1, sc_core::SC_NS));
        // W*H cycles + fill (R = (k-1)/2 rows + R pixels + depth) at 10 ns; the feeder runs unthrottled.
        const double cycles = (sc_core::sc_time_stamp() - t0).to_seconds() / 10e-9;
        EXPECT_NEAR(cycles, 40 * 20 + 1 * 40 + 1 + mean3_depth(), 2.0);
        EXPECT_TRUE(irq) << "ap_done interrupt";
        const uint32_t ctrl = b.rd(0, mr::CTRL::offset);
        EXPECT_TRUE(ctrl & mr::CTRL::AP_DONE::mask);
        EXPECT_FALSE(b.rd(0, mr::CTRL::offset) & mr::CTRL::AP_DONE::mask) << "ap_done clears on read";
        b.wr(0, mr::ISR::offset, mr::ISR::AP_DONE::mask);
        EXPECT_FALSE(irq) << "ISR toggles on write 1";
    };
    bench.run();
    const auto r = mean->report();
    EXPECT_EQ(r.at("frames"), 1);
    EXPECT_EQ(r.at("first_pixel_latency_cycles"), 1 * 40 + 1 + mean3_depth()) << "of the last frame's width";
}

struct MeanRig {
    std::unique_ptr<StreamBlock> mean = make_hls_block(block_config("mean", "mean_filter", {{"window", 3}}));
    AxiStreamChannel in{"in", 8, 16, 100000000}, out{"out", 8, 16, 100000000};
    MeanRig() {
        mean->connect("s_axis", &in);
        mean->connect("m_axis", &out);
    }
};

TEST(StreamBlock, ParametersWrittenWhileRunningApplyToTheNextFrame) {
    MeanRig rig;
    Bench bench("bench", {rig.mean.get()});
    const k::Image8 a = texture(40, 20, 3), b2 = texture(24, 10, 4);
    bench.body = [&](Bench& b) {
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { feed(rig.in, a, 40); });
        sc_core::wait(sc_time(2, sc_core::SC_US));
        b.wr(0, mr::WIDTH::offset, 24);  // mid-frame: latched at the next ap_start
        b.wr(0, mr::HEIGHT::offset, 10);
        EXPECT_EQ(collect(rig.out, 40, 20), k::mean_filter(a, k::MeanParams{3}));
        b.wr(0, mr::CTRL::offset, mr::CTRL::AP_START::mask);
        sc_core::sc_spawn([&] { feed(rig.in, b2, 64); });
        EXPECT_EQ(collect(rig.out, 24, 10), k::mean_filter(b2, k::MeanParams{3}));
    };
    bench.run();
    EXPECT_EQ(rig.mean->report().at("writes_while_running"), 2);
    EXPECT_EQ(rig.mean->report().at("frames"), 2);
}

TEST(StreamBlock, OutOfRangeSizeCompletesAtOnceAndShortImageIsZeroFilled) {
    MeanRig rig;
    Bench bench("bench", {rig.mean.get()});
    const k::Image8 full = texture(40, 20, 6);
    k::Image8 shorter(40, 12);
    std::copy(full.pixels.begin(), full.pixels.begin() + 40 * 12, shorter.pixels.begin());
    bench.body = [&](Bench& b) {
        b.start(0, 65, 20);  // max_width is 64
        sc_core::wait(sc_time(1, sc_core::SC_NS));
        EXPECT_TRUE(b.rd(0, mr::CTRL::offset) & mr::CTRL::AP_DONE::mask) << "rejected start: done at once";
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { feed(rig.in, shorter, 40); });  // TLAST after 12 of 20 lines
        k::Image8 padded(40, 20, 0);
        std::copy(shorter.pixels.begin(), shorter.pixels.end(), padded.pixels.begin());
        EXPECT_EQ(collect(rig.out, 40, 20), k::mean_filter(padded, k::MeanParams{3}));
    };
    bench.run();
    const auto r = rig.mean->report();
    EXPECT_EQ(r.at("rejected_starts"), 1);
    EXPECT_EQ(r.at("tlast_early"), 1);
    EXPECT_EQ(r.at("frames"), 1);
}

TEST(StreamBlock, LatencyKeyOverridesTheCatalogFormula) {
    // A depth taken from an HLS synthesis report instead of the catalog's formula.
    auto mean = make_hls_block(block_config("mean", "mean_filter", {{"window", 3}, {"latency", 40}}));
    AxiStreamChannel in("in", 8, 16, 100000000), out("out", 8, 16, 100000000);
    mean->connect("s_axis", &in);
    mean->connect("m_axis", &out);
    Bench bench("bench", {mean.get()});
    const k::Image8 img = texture(40, 20, 5);
    sc_time elapsed;
    bench.body = [&](Bench& b) {
        b.start(0, 40, 20);
        sc_core::sc_spawn([&] { feed(in, img, 40); });
        const sc_time t0 = sc_core::sc_time_stamp();
        collect(out, 40, 20);
        elapsed = sc_core::sc_time_stamp() - t0;
    };
    bench.run();
    EXPECT_EQ(mean->report().at("depth_cycles"), 40);
    EXPECT_EQ(mean->report().at("first_pixel_latency_cycles"), 1 * 40 + 1 + 40);
    EXPECT_NEAR(elapsed.to_seconds() / 10e-9, 40 * 20 + 1 * 40 + 1 + 40, 2.0);
}

TEST(StreamBlock, CensusChainEqualsFramePipelineBitForBit) {
    std::vector<std::unique_ptr<StreamBlock>> blocks;
    blocks.push_back(make_hls_block(block_config("mean_l", "mean_filter", {{"window", 3}})));
    blocks.push_back(make_hls_block(block_config("mean_r", "mean_filter", {{"window", 3}})));
    blocks.push_back(make_hls_block(block_config("census_l", "census_transform", {{"window", 7}})));
    blocks.push_back(make_hls_block(block_config("census_r", "census_transform", {{"window", 7}})));
    blocks.push_back(make_hls_block(
        block_config("corr", "hamming_correlation", {{"max_disparity", 15}, {"census_bits", 48}})));
    blocks.push_back(make_hls_block(block_config("lrc", "lr_check", {{"max_disparity", 15}})));
    blocks.push_back(make_hls_block(block_config("median", "median_filter", {{"window", 3}})));
    std::deque<AxiStreamChannel> ch;
    auto link = [&](StreamBlock* from, const char* out, StreamBlock* to, const char* in, unsigned bits) {
        ch.emplace_back(std::string(out) + "->" + in, bits, 16, 100000000);
        if (from) from->connect(out, &ch.back());
        if (to) to->connect(in, &ch.back());
        return &ch.back();
    };
    AxiStreamChannel* left = link(nullptr, "", blocks[0].get(), "s_axis", 8);
    AxiStreamChannel* right = link(nullptr, "", blocks[1].get(), "s_axis", 8);
    link(blocks[0].get(), "m_axis", blocks[2].get(), "s_axis", 8);
    link(blocks[1].get(), "m_axis", blocks[3].get(), "s_axis", 8);
    link(blocks[2].get(), "m_axis", blocks[4].get(), "s_axis_left", 64);
    link(blocks[3].get(), "m_axis", blocks[4].get(), "s_axis_right", 64);
    link(blocks[4].get(), "m_axis_disp_lr", blocks[5].get(), "s_axis_disp_lr", 8);
    link(blocks[4].get(), "m_axis_disp_rl", blocks[5].get(), "s_axis_disp_rl", 8);
    link(blocks[5].get(), "m_axis", blocks[6].get(), "s_axis", 8);
    AxiStreamChannel* result = link(blocks[6].get(), "m_axis", nullptr, "", 8);
    std::vector<StreamBlock*> raw;
    for (auto& b : blocks) raw.push_back(b.get());
    Bench bench("bench", raw);
    const k::Image8 l = texture(48, 24, 2);
    k::Image8 r(48, 24);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 48; ++x) r.at(x, y) = l.at(std::min(47, x + 5), y);  // disparity 5
    k::PipelineParams p;
    p.max_disparity = 15;
    p.lr_delta = 2;
    bench.body = [&](Bench& b) {
        b.wr(5, regs::lr_check::DELTA::offset, 2);
        for (int frame = 0; frame < 2; ++frame) {
            for (unsigned i = 0; i < blocks.size(); ++i) b.start(i, 48, 24);
            sc_core::sc_spawn([&] { feed(*left, l, 128); });
            sc_core::sc_spawn([&] { feed(*right, r, 100); });
            EXPECT_EQ(collect(*result, 48, 24), k::census_pipeline(l, r, p)) << "frame " << frame;
        }
    };
    bench.run();
    EXPECT_EQ(blocks[2]->report().at("bram18k"), 2) << "6 rows x 8 bits = 48 bits x 64 deep: two 512x36 tiles";
    model::census_transform::Params census;
    census.window = 7;
    EXPECT_EQ(blocks[2]->report().at("depth_cycles"), model::census_transform::default_latency(census));
}

}  // namespace
}  // namespace stereovp
