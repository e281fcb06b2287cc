// The window blocks' RTL test: frames through the Verilated block against the
// kernel's line-streaming form (models/kernels/window.h), on Aloe crops and
// random frames, with random input gaps and output back-pressure; one frame at
// full rate checks the latency: R x WIDTH + R positions of look-ahead plus LATENCY.
#pragma once

#include "tests/models/kernels/kernel_test_util.h"
#include "tests/rtl/rtl_harness.h"

namespace stereovp::rtl_test {

/// The frames every window block runs: Aloe crops, random frames, degenerate sizes
/// (narrower than the window's radius too); all within the smallest tested
/// instance's 64 x 32 maximum.
inline std::vector<kernels::Image8> window_frames() {
    using kernels::test::aloe_crop;
    using kernels::test::random_image;
    std::vector<kernels::Image8> frames = {aloe_crop(600, 400, 64, 32), aloe_crop(200, 700, 57, 31),
                                           random_image(37, 23, 11), random_image(2, 2, 12),
                                           random_image(1, 7, 13), random_image(5, 1, 14),
                                           random_image(1, 1, 15), random_image(16, 9, 16, 250, 255),
                                           random_image(30, 20, 17, 63, 66)};  // many ties
    for (const auto& f : frames) EXPECT_FALSE(f.empty()) << "opencv-doc's Aloe images are needed";
    return frames;
}

/// Runs `frames` through the block (one 8-bit input, one output of Out) and
/// compares each with `Stream` over the same frame.
template <typename Stream, typename Params, typename Out>
void check_window_block(const Params& kernel_params, int seed) {
    const auto params = read_params(STEREOVP_RTL_PARAMS);
    const long k = params.at("WINDOW"), latency = params.at("LATENCY");
    BlockDriver drv{unsigned(seed)};
    Vblk& m = drv.model();
    drv.add_input({&m.s_axis_tdata, 1, &m.s_axis_tvalid, &m.s_axis_tready, {}});
    drv.add_output({&m.m_axis_tdata, sizeof(Out), &m.m_axis_tvalid, &m.m_axis_tready, &m.m_axis_tlast,
                    &m.m_axis_tuser, {}, {}, {}});
    bool first = true;
    for (const kernels::Image8& img : window_frames()) {
        // The first frame at full rate (exact latency), the rest with random traffic.
        drv.set_traffic(first ? 100 : 70, first ? 100 : 60);
        const uint64_t start = drv.cycle();
        run_frame(drv, img.width, img.height, {beats_of(img.pixels)});
        if (::testing::Test::HasFatalFailure()) return;
        if (first) {
            const long lag = (k / 2) * img.width + k / 2;
            EXPECT_EQ(drv.first_latency(), lag + latency) << "first output after R rows + R pixels + LATENCY";
            EXPECT_LE(drv.cycle() - start, uint64_t(img.width) * img.height + lag + latency + 40)
                << "one pixel per clock";
            first = false;
        }
        Stream stream(kernel_params, img.width);
        const auto want = kernels::test::run_stream<Out>(stream, img);
        std::vector<uint64_t> expect(want.pixels.begin(), want.pixels.end());
        const auto& got = drv.outputs()[0].beats;
        ASSERT_EQ(got.size(), expect.size());
        for (std::size_t i = 0; i < got.size(); ++i)
            ASSERT_EQ(got[i], expect[i]) << img.width << "x" << img.height << " pixel (" << i % img.width << ", "
                                         << i / img.width << ")";
    }
}

}  // namespace stereovp::rtl_test
