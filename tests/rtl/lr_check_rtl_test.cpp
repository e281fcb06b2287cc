// lr_check RTL against kernels::ValidationStream: DELTA (0 acts as 1) and the
// run-time MAX_DISPARITY, on Aloe's correlation maps and random disparities.
#include "models/kernels/validation.h"
#include "tests/rtl/pair_inputs.h"
#include "tests/rtl/rtl_harness.h"
#include "stereovp/regs/lr_check.h"

namespace stereovp::rtl_test {

namespace {

namespace lr = regs::lr_check;

void check(BlockDriver& drv, const kernels::DisparityPair& maps, int delta, int runtime_d, int synthesised_d) {
    const int w = maps.left_to_right.width, h = maps.left_to_right.height;
    run_frame(drv, w, h, {beats_of(maps.left_to_right.pixels), beats_of(maps.right_to_left.pixels)},
              {{lr::DELTA::offset, uint32_t(delta)}, {lr::MAX_DISPARITY::offset, uint32_t(runtime_d)}});
    if (::testing::Test::HasFatalFailure()) return;
    kernels::ValidationStream stream({std::min(runtime_d, synthesised_d), delta ? delta : 1}, w);
    for (int y = 0; y < h; ++y) {
        const uint8_t* want = stream.push(maps.left_to_right.row(y), maps.right_to_left.row(y));
        for (int x = 0; x < w; ++x)
            ASSERT_EQ(drv.outputs()[0].beats[std::size_t(y) * w + x], want[x])
                << w << "x" << h << " delta " << delta << " (" << x << ", " << y << ")";
    }
}

kernels::DisparityPair random_maps(int w, int h, int top, unsigned seed) {
    return {kernels::test::random_image(w, h, seed, 0, top), kernels::test::random_image(w, h, seed + 1, 0, top)};
}

}  // namespace

TEST(LrCheckRtl, EqualsTheKernelStreamOnAloeMapsAndRandomDisparities) {
    const auto params = read_params(STEREOVP_RTL_PARAMS);
    const int d = int(params.at("MAX_DISPARITY"));
    const long latency = params.at("LATENCY");
    BlockDriver drv(5);
    Vblk& m = drv.model();
    drv.add_input({&m.s_axis_disp_lr_tdata, 1, &m.s_axis_disp_lr_tvalid, &m.s_axis_disp_lr_tready, {}});
    drv.add_input({&m.s_axis_disp_rl_tdata, 1, &m.s_axis_disp_rl_tvalid, &m.s_axis_disp_rl_tready, {}});
    drv.add_output({&m.m_axis_tdata, 1, &m.m_axis_tvalid, &m.m_axis_tready, &m.m_axis_tlast, &m.m_axis_tuser,
                    {}, {}, {}});

    // 64 x 10: within every tested instance's MAX_WIDTH x MAX_HEIGHT (64 x 32 the smallest).
    const CodePair codes = aloe_codes(450, 420, 64, 10, 48);
    const kernels::DisparityPair aloe =
        codes.left.empty() ? random_maps(64, 10, d, 20) : kernels::correlate(codes.left, codes.right, {d});
    const uint64_t start = drv.cycle();
    check(drv, aloe, 2, d, d);
    EXPECT_EQ(drv.first_latency(), latency);
    EXPECT_LE(drv.cycle() - start, uint64_t(64 * 10) + uint64_t(latency) + 40);

    drv.set_traffic(70, 60);
    for (int delta : {0, 1, 3}) check(drv, aloe, delta, d, d);
    check(drv, aloe, 2, d / 2, d);                       // inputs above d/2 become invalid
    check(drv, random_maps(45, 7, d + 1, 30), 2, d, d);  // invalid inputs (d + 1)
    check(drv, random_maps(45, 7, 255, 32), 4, 255, d);  // any byte; run-time d above the synthesised
    check(drv, random_maps(1, 4, d, 34), 1, d, d);
}

}  // namespace stereovp::rtl_test
