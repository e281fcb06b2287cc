// hamming_correlation RTL against kernels::CorrelationStream: both maps, the
// synthesised and a smaller run-time MAX_DISPARITY, Aloe and random codes.
#include "tests/rtl/pair_inputs.h"
#include "tests/rtl/rtl_harness.h"
#include "stereovp/regs/hamming_correlation.h"

namespace stereovp::rtl_test {

namespace {

void check(BlockDriver& drv, const CodePair& codes, int runtime_d, int synthesised_d) {
    const int w = codes.left.width, h = codes.left.height;
    run_frame(drv, w, h, {beats_of(codes.left.pixels), beats_of(codes.right.pixels)},
              {{regs::hamming_correlation::MAX_DISPARITY::offset, uint32_t(runtime_d)}});
    if (::testing::Test::HasFatalFailure()) return;
    kernels::CorrelationStream stream({std::min(runtime_d, synthesised_d)}, w);
    for (int y = 0; y < h; ++y) {
        const auto lines = stream.push(codes.left.row(y), codes.right.row(y));
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            ASSERT_EQ(drv.outputs()[0].beats[i], lines.left_to_right[x]) << w << "x" << h << " LR (" << x << ", " << y << ")";
            ASSERT_EQ(drv.outputs()[1].beats[i], lines.right_to_left[x]) << w << "x" << h << " RL (" << x << ", " << y << ")";
        }
    }
}

}  // namespace

TEST(HammingCorrelationRtl, EqualsTheKernelStreamOnAloeAndRandomCodes) {
    const auto params = read_params(STEREOVP_RTL_PARAMS);
    const int d = int(params.at("MAX_DISPARITY")), bits = int(params.at("CENSUS_BITS"));
    const long latency = params.at("LATENCY");
    BlockDriver drv(4);
    Vblk& m = drv.model();
    drv.add_input({&m.s_axis_left_tdata, 8, &m.s_axis_left_tvalid, &m.s_axis_left_tready, {}});
    drv.add_input({&m.s_axis_right_tdata, 8, &m.s_axis_right_tvalid, &m.s_axis_right_tready, {}});
    drv.add_output({&m.m_axis_disp_lr_tdata, 1, &m.m_axis_disp_lr_tvalid, &m.m_axis_disp_lr_tready,
                    &m.m_axis_disp_lr_tlast, &m.m_axis_disp_lr_tuser, {}, {}, {}});
    drv.add_output({&m.m_axis_disp_rl_tdata, 1, &m.m_axis_disp_rl_tvalid, &m.m_axis_disp_rl_tready,
                    &m.m_axis_disp_rl_tlast, &m.m_axis_disp_rl_tuser, {}, {}, {}});

    // 64 x 12: within every tested instance's MAX_WIDTH x MAX_HEIGHT (64 x 32 the smallest).
    CodePair aloe = aloe_codes(500, 500, 64, 12, bits);
    if (aloe.left.empty()) aloe = {random_codes(64, 12, bits, 5), random_codes(64, 12, bits, 6)};
    const uint64_t start = drv.cycle();
    check(drv, aloe, d, d);                      // full rate: exact latency, one pixel per clock
    EXPECT_EQ(drv.first_latency(), latency);
    EXPECT_LE(drv.cycle() - start, uint64_t(64 * 12) + uint64_t(latency) + 40);

    drv.set_traffic(70, 60);
    check(drv, aloe, d / 3, d);                  // a smaller run-time range
    check(drv, aloe, 255, d);                    // above the synthesised range: acts as it
    check(drv, {random_codes(37, 9, bits, 7), random_codes(37, 9, bits, 8)}, d, d);
    check(drv, {random_codes(d + 9, 5, bits, 9, 2), random_codes(d + 9, 5, bits, 10, 2)}, d, d);  // ties
    check(drv, {random_codes(1, 3, bits, 11), random_codes(1, 3, bits, 12)}, d, d);
    check(drv, {random_codes(3, 1, bits, 13), random_codes(3, 1, bits, 14)}, d, d);
}

}  // namespace stereovp::rtl_test
