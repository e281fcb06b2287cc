// xsobel_prefilter: the x-Sobel kernel's line stream behind the block's
// registers and streams; PRE_FILTER_CAP is latched at ap_start.
#include "models/accel/hls_block_registry.h"
#include "models/accel/window_block.h"
#include "models/kernels/xsobel_prefilter.h"
#include "stereovp/model/xsobel_prefilter.h"

namespace stereovp {

namespace {

namespace xr = regs::xsobel_prefilter;

class XSobelBlock : public WindowBlock<model::xsobel_prefilter::Model, kernels::XSobelStream, kernels::XSobelParams,
                                       std::uint8_t> {
public:
    XSobelBlock(const std::string& name, const Model::Params& p) : WindowBlock(name, p, kernels::XSobelParams{}) {
        watch_parameter(xr::PRE_FILTER_CAP::offset);
    }

private:
    void latch_parameters() override {
        const auto cap = regs().get(xr::PRE_FILTER_CAP::offset) & xr::PRE_FILTER_CAP::VALUE::mask;
        kernel_params().pre_filter_cap = cap ? int(cap) : 1;
    }
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(xsobel_prefilter, XSobelBlock);

}  // namespace stereovp
