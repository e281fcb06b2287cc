#include "models/kernels/census.h"
#include "tests/rtl/window_rtl_test.h"

namespace stereovp::rtl_test {

TEST(CensusTransformRtl, EqualsTheKernelStreamOnAloeAndRandomFrames) {
    kernels::CensusParams p;
    p.size = int(read_params(STEREOVP_RTL_PARAMS).at("WINDOW"));
    check_window_block<kernels::CensusStream, kernels::CensusParams, uint64_t>(p, 2);
}

}  // namespace stereovp::rtl_test
