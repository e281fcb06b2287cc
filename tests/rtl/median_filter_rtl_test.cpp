#include "models/kernels/median_filter.h"
#include "tests/rtl/window_rtl_test.h"

namespace stereovp::rtl_test {

TEST(MedianFilterRtl, EqualsTheKernelStreamOnAloeAndRandomFrames) {
    kernels::MedianParams p;
    p.size = int(read_params(STEREOVP_RTL_PARAMS).at("WINDOW"));
    check_window_block<kernels::MedianFilterStream, kernels::MedianParams, uint8_t>(p, 3);
}

}  // namespace stereovp::rtl_test
