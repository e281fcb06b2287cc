#include "models/kernels/mean_filter.h"
#include "tests/rtl/window_rtl_test.h"

namespace stereovp::rtl_test {

TEST(MeanFilterRtl, EqualsTheKernelStreamOnAloeAndRandomFrames) {
    kernels::MeanParams p;
    p.size = int(read_params(STEREOVP_RTL_PARAMS).at("WINDOW"));
    check_window_block<kernels::MeanFilterStream, kernels::MeanParams, uint8_t>(p, 1);
}

}  // namespace stereovp::rtl_test
