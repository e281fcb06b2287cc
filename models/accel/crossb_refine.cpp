// crossb_refine: both matching maps in, the refined left map out, through the
// cross-based refinement kernel's line stream; TAU and DELTA are latched at
// ap_start. The inpainting needs the whole voted row, so an output row waits
// one input row more than its centred window of 2 max_arm + 1 rows alone would.
#include <algorithm>

#include "models/accel/hls_block_registry.h"
#include "models/accel/pair_stream_block.h"
#include "models/kernels/crossb_refine.h"
#include "stereovp/model/crossb_refine.h"

namespace stereovp {

namespace {

namespace cr = regs::crossb_refine;

class CrossbRefineBlock
    : public MapPairBlock<model::crossb_refine::Model, kernels::CrossbRefineStream, kernels::CrossbRefineParams> {
public:
    CrossbRefineBlock(const std::string& name, const Model::Params& p) : MapPairBlock(name, p, kernel(p)) {
        // Row y is voted once input row y + L is in; its inpainting needs the whole
        // voted row before the first pixel leaves: one row more.
        set_lag(unsigned(p.max_arm + 1), 0);
        for (uint32_t r : {cr::TAU::offset, cr::DELTA::offset}) watch_parameter(r);
    }

private:
    static kernels::CrossbRefineParams kernel(const Model::Params& p) {
        auto k = kernels::CrossbRefineParams::with_arm(p.max_arm);
        k.max_disparity = p.max_disparity;
        return k;
    }
    void latch_parameters() override {
        kernel_params().tau = std::max(int(regs().get(cr::TAU::offset) & cr::TAU::VALUE::mask), 1);
        kernel_params().delta = std::max(int(regs().get(cr::DELTA::offset) & cr::DELTA::VALUE::mask), 1);
    }
};

}  // namespace

STEREOVP_REGISTER_HLS_BLOCK(crossb_refine, CrossbRefineBlock);

}  // namespace stereovp
